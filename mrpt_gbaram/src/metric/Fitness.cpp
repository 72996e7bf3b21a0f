#include "metric/Fitness.h"
#include "metric/GridValues.h"

#include <cmath>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

namespace mrpt_gbaram
{
namespace
{
/** Cell index of a world coordinate: floor((u - origin) / res). Using a
 * precomputed 1/res and a floor on float keeps the loop cheap. */
inline int cellOf(float u, float origin, float invRes)
{
	return static_cast<int>(std::floor((u - origin) * invRes));
}
}  // namespace

double fitnessPaper(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	const auto& lut = RawCellTables::instance();
	const auto& cells = grid.getRawMap();
	const int sx = static_cast<int>(grid.getSizeX());
	const int sy = static_cast<int>(grid.getSizeY());
	const float ox = grid.getXMin(), oy = grid.getYMin();
	const float inv = 1.0f / grid.getResolution();
	const float c = static_cast<float>(std::cos(p.phi));
	const float s = static_cast<float>(std::sin(p.phi));
	const float px = static_cast<float>(p.x), py = static_cast<float>(p.y);
	double sum = 0;
	const std::size_t n = b.size();
	for (std::size_t i = 0; i < n; i++)
	{
		const float wx = px + c * b.x[i] - s * b.y[i];
		const float wy = py + s * b.x[i] + c * b.y[i];
		// Algorithm 1's index, ceil(alpha_Map u) (see paperCellIndex()).
		const int cx = static_cast<int>(std::ceil((wx - ox) * inv)) - 1;
		const int cy = static_cast<int>(std::ceil((wy - oy) * inv)) - 1;
		if (cx < 0 || cy < 0 || cx >= sx || cy >= sy) continue;
		sum += lut.paper(cells[static_cast<std::size_t>(cx + cy * sx)]);
	}
	return sum;
}

namespace
{
/** What fieldSum needs of the field and the candidate pose. */
struct FieldPose
{
	const float* data;
	int sx, sy;
	float ox, oy, inv, c, s, px, py;
};

/** Eq. 6 on the field, one beam after the other: `sum` plus the field
 * values under the beam endpoints, beams off the field skipped. */
float fieldSumScalar(
	const FieldPose& f, const float* bx, const float* by, std::size_t n, float sum = 0)
{
	for (std::size_t i = 0; i < n; i++)
	{
		const float wx = f.px + f.c * bx[i] - f.s * by[i];
		const float wy = f.py + f.s * bx[i] + f.c * by[i];
		const int cx = cellOf(wx, f.ox, f.inv), cy = cellOf(wy, f.oy, f.inv);
		if (static_cast<unsigned>(cx) >= static_cast<unsigned>(f.sx) ||
			static_cast<unsigned>(cy) >= static_cast<unsigned>(f.sy))
			continue;
		sum += f.data[cx + cy * f.sx];
	}
	return sum;
}

#if defined(__GNUC__) && defined(__x86_64__)
#define GBARAM_FIELD_AVX2 1
/** The same sum with AVX2: eight beams transformed, floored and gathered
 * at once, then added one by one in beam order, so that the result is
 * bit for bit that of fieldSumScalar (same float operations in the same
 * order, no fused multiply-add; an off-field beam adds +0). */
__attribute__((target("avx2"))) float fieldSumAvx2(
	const FieldPose& f, const float* bx, const float* by, std::size_t n)
{
	const __m256 c = _mm256_set1_ps(f.c), s = _mm256_set1_ps(f.s);
	const __m256 px = _mm256_set1_ps(f.px), py = _mm256_set1_ps(f.py);
	const __m256 ox = _mm256_set1_ps(f.ox), oy = _mm256_set1_ps(f.oy);
	const __m256 inv = _mm256_set1_ps(f.inv);
	const __m256i sx = _mm256_set1_epi32(f.sx), sy = _mm256_set1_epi32(f.sy);
	const __m256i minus1 = _mm256_set1_epi32(-1);
	alignas(32) float v[8];
	float sum = 0;
	std::size_t i = 0;
	for (; i + 8 <= n; i += 8)
	{
		const __m256 x = _mm256_loadu_ps(bx + i), y = _mm256_loadu_ps(by + i);
		const __m256 wx = _mm256_sub_ps(
			_mm256_add_ps(px, _mm256_mul_ps(c, x)), _mm256_mul_ps(s, y));
		const __m256 wy = _mm256_add_ps(
			_mm256_add_ps(py, _mm256_mul_ps(s, x)), _mm256_mul_ps(c, y));
		const __m256i cx = _mm256_cvttps_epi32(
			_mm256_floor_ps(_mm256_mul_ps(_mm256_sub_ps(wx, ox), inv)));
		const __m256i cy = _mm256_cvttps_epi32(
			_mm256_floor_ps(_mm256_mul_ps(_mm256_sub_ps(wy, oy), inv)));
		const __m256i in = _mm256_and_si256(
			_mm256_and_si256(_mm256_cmpgt_epi32(cx, minus1), _mm256_cmpgt_epi32(sx, cx)),
			_mm256_and_si256(_mm256_cmpgt_epi32(cy, minus1), _mm256_cmpgt_epi32(sy, cy)));
		const __m256i idx = _mm256_add_epi32(cx, _mm256_mullo_epi32(cy, sx));
		_mm256_store_ps(
			v,
			_mm256_mask_i32gather_ps(_mm256_setzero_ps(), f.data, idx, _mm256_castsi256_ps(in), 4));
		for (int k = 0; k < 8; k++) sum += v[k];
	}
	// The last n % 8 beams, continuing the same running sum.
	return fieldSumScalar(f, bx + i, by + i, n - i, sum);
}
#endif

FieldPose fieldPose(const MatchField& f, const mrpt::math::TPose2D& p)
{
	return FieldPose{
		f.data(),
		f.sizeX(),
		f.sizeY(),
		static_cast<float>(f.xMin()),
		static_cast<float>(f.yMin()),
		static_cast<float>(1.0 / f.resolution()),
		static_cast<float>(std::cos(p.phi)),
		static_cast<float>(std::sin(p.phi)),
		static_cast<float>(p.x),
		static_cast<float>(p.y)};
}
}  // namespace

double fitnessField(const MatchField& f, const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	const FieldPose fp = fieldPose(f, p);
#ifdef GBARAM_FIELD_AVX2
	static const bool avx2 = __builtin_cpu_supports("avx2");
	if (avx2) return fieldSumAvx2(fp, b.x.data(), b.y.data(), b.size());
#endif
	return fieldSumScalar(fp, b.x.data(), b.y.data(), b.size());
}

double fitnessFieldScalar(const MatchField& f, const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	return fieldSumScalar(fieldPose(f, p), b.x.data(), b.y.data(), b.size());
}

double fitnessFieldWithGradient(
	const MatchField& f, const ScanBeams& b, const mrpt::math::TPose2D& p, double grad[3])
{
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	grad[0] = grad[1] = grad[2] = 0;
	double sum = 0;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double lx = b.x[i], ly = b.y[i];
		const double wx = p.x + c * lx - s * ly;
		const double wy = p.y + s * lx + c * ly;
		double gx, gy;
		sum += f.bilinear(wx, wy, gx, gy);
		grad[0] += gx;
		grad[1] += gy;
		// d(wx)/dphi = -s lx - c ly ; d(wy)/dphi = c lx - s ly
		grad[2] += gx * (-s * lx - c * ly) + gy * (c * lx - s * ly);
	}
	return sum;
}

}  // namespace mrpt_gbaram
