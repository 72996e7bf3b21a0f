#include <mrpt/core/exceptions.h>
#include "metric/GridValues.h"
#include "metric/MatchField.h"

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
MatchField::MatchField(double sigma) : sigma_(sigma) {}

void MatchField::setSigma(double sigma)
{
	ASSERTMSG_(sigma > 0, "MatchField: sigma must be > 0");
	sigma_ = sigma;
	kernel_.clear();
	std::fill(data_.begin(), data_.end(), 0.0f);
	std::fill(stamped_.begin(), stamped_.end(), 0);
	stamped_count_ = 0;
}

void MatchField::buildKernel()
{
	kernel_.clear();
	const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma_ / res_)));
	kernel_radius_ = r;
	for (int dy = -r; dy <= r; dy++)
		for (int dx = -r; dx <= r; dx++)
		{
			const double d2 = (dx * dx + dy * dy) * res_ * res_;
			if (d2 > 9.0 * sigma_ * sigma_ * (1.0 + 1e-9)) continue;
			kernel_.push_back(
				{dx, dy, static_cast<float>(std::exp(-0.5 * d2 / (sigma_ * sigma_)))});
		}
}

void MatchField::syncGeometry(const mrpt::maps::COccupancyGridMap2D& grid)
{
	const int nsx = static_cast<int>(grid.getSizeX());
	const int nsy = static_cast<int>(grid.getSizeY());
	const double nres = grid.getResolution();
	const double nx0 = grid.getXMin(), ny0 = grid.getYMin();
	if (nsx == sx_ && nsy == sy_ && nres == res_ && nx0 == x0_ && ny0 == y0_) return;
	std::vector<float> nd(static_cast<std::size_t>(nsx) * nsy, 0.0f);
	std::vector<uint8_t> ns(nd.size(), 0);
	std::vector<uint8_t> nh(hit_counts_ ? nd.size() : 0, 0);
	if (res_ == nres && !data_.empty())
	{
		// MRPT grows grids by whole cells: the old origin sits on the new
		// lattice.
		const int ox = static_cast<int>(std::lround((x0_ - nx0) / nres));
		const int oy = static_cast<int>(std::lround((y0_ - ny0) / nres));
		for (int y = 0; y < sy_; y++)
		{
			const int ty = y + oy;
			if (ty < 0 || ty >= nsy) continue;
			for (int x = 0; x < sx_; x++)
			{
				const int tx = x + ox;
				if (tx < 0 || tx >= nsx) continue;
				const std::size_t from = static_cast<std::size_t>(x + y * sx_);
				const std::size_t to = static_cast<std::size_t>(tx + ty * nsx);
				nd[to] = data_[from];
				ns[to] = stamped_[from];
				if (hit_counts_) nh[to] = hits_[from];
			}
		}
	}
	else
		stamped_count_ = 0;
	const bool resChanged = res_ != nres;
	data_.swap(nd);
	stamped_.swap(ns);
	hits_.swap(nh);
	sx_ = nsx;
	sy_ = nsy;
	res_ = nres;
	x0_ = nx0;
	y0_ = ny0;
	if (resChanged || kernel_.empty()) buildKernel();
}

void MatchField::reset(const mrpt::maps::COccupancyGridMap2D& grid)
{
	const double nres = grid.getResolution();
	const bool resChanged = res_ != nres;
	sx_ = static_cast<int>(grid.getSizeX());
	sy_ = static_cast<int>(grid.getSizeY());
	res_ = nres;
	x0_ = grid.getXMin();
	y0_ = grid.getYMin();
	const std::size_t n = static_cast<std::size_t>(sx_) * static_cast<std::size_t>(sy_);
	data_.assign(n, 0.0f);
	stamped_.assign(n, 0);
	if (hit_counts_) hits_.assign(n, 0);
	stamped_count_ = 0;
	if (resChanged || kernel_.empty()) buildKernel();
}

void MatchField::enableHitCounts()
{
	if (hit_counts_) return;
	hit_counts_ = true;
	hits_.assign(data_.size(), 0);
}

unsigned MatchField::addHit(int cx, int cy, bool restart)
{
	if (!hit_counts_ || cx < 0 || cy < 0 || cx >= sx_ || cy >= sy_) return 0;
	uint8_t& h = hits_[static_cast<std::size_t>(cx + cy * sx_)];
	if (restart)
		h = 1;
	else if (h < 255)
		h++;
	return h;
}

void MatchField::stamp(int cx, int cy, float weight)
{
	if (cx < 0 || cy < 0 || cx >= sx_ || cy >= sy_) return;
	const std::size_t idx = static_cast<std::size_t>(cx + cy * sx_);
	const auto w8 = static_cast<uint8_t>(std::clamp(weight, 0.0f, 1.0f) * 255.0f + 0.5f);
	// Re-stamp only on a clear gain (1/16), to keep the cost bounded.
	if (w8 == 0 || (stamped_[idx] && w8 < stamped_[idx] + 16)) return;
	if (!stamped_[idx]) stamped_count_++;
	stamped_[idx] = w8;
	const float wf = w8 / 255.0f;
	if (kernel_.empty()) buildKernel();
	for (const auto& k : kernel_)
	{
		const int x = cx + k.dx, y = cy + k.dy;
		if (x < 0 || y < 0 || x >= sx_ || y >= sy_) continue;
		float& v = data_[static_cast<std::size_t>(x + y * sx_)];
		v = std::max(v, wf * k.v);
	}
}

void MatchField::stampInto(int cx, int cy, float w, int x0, int x1, int y0, int y1)
{
	for (const auto& k : kernel_)
	{
		const int x = cx + k.dx, y = cy + k.dy;
		if (x < x0 || y < y0 || x > x1 || y > y1) continue;
		float& v = data_[static_cast<std::size_t>(x + y * sx_)];
		v = std::max(v, w * k.v);
	}
}

bool MatchField::unstamp(int cx, int cy)
{
	if (!stamped(cx, cy)) return false;
	stamped_[static_cast<std::size_t>(cx + cy * sx_)] = 0;
	stamped_count_--;
	if (kernel_.empty()) buildKernel();
	// Every cell within the kernel's reach of (cx, cy) is cleared and
	// re-stamped by the stamps that reach it: those within twice the reach.
	const int r = kernel_radius_;
	const int x0 = std::max(0, cx - r), x1 = std::min(sx_ - 1, cx + r);
	const int y0 = std::max(0, cy - r), y1 = std::min(sy_ - 1, cy + r);
	for (int y = y0; y <= y1; y++)
		std::fill(data_.begin() + x0 + y * sx_, data_.begin() + x1 + 1 + y * sx_, 0.0f);
	const int qx0 = std::max(0, cx - 2 * r), qx1 = std::min(sx_ - 1, cx + 2 * r);
	const int qy0 = std::max(0, cy - 2 * r), qy1 = std::min(sy_ - 1, cy + 2 * r);
	for (int qy = qy0; qy <= qy1; qy++)
		for (int qx = qx0; qx <= qx1; qx++)
			if (const uint8_t w = stamped_[static_cast<std::size_t>(qx + qy * sx_)])
				stampInto(qx, qy, w / 255.0f, x0, x1, y0, y1);
	return true;
}

void MatchField::rebuildFrom(const mrpt::maps::COccupancyGridMap2D& grid, float min_paper_value)
{
	syncGeometry(grid);
	std::fill(data_.begin(), data_.end(), 0.0f);
	std::fill(stamped_.begin(), stamped_.end(), 0);
	stamped_count_ = 0;
	const auto& lut = RawCellTables::instance();
	for (int y = 0; y < sy_; y++)
	{
		const auto* row = grid.getRow(y);
		for (int x = 0; x < sx_; x++)
			if (const float v = lut.paper(row[x]); v >= min_paper_value) stamp(x, y, v);
	}
}

float MatchField::bilinear(double x, double y, double& gx, double& gy) const
{
	// Cell centres sit at x0 + (i + 0.5) res.
	const double fx = (x - x0_) / res_ - 0.5, fy = (y - y0_) / res_ - 0.5;
	const int ix = static_cast<int>(std::floor(fx));
	const int iy = static_cast<int>(std::floor(fy));
	const double ax = fx - ix, ay = fy - iy;
	const double v00 = at(ix, iy), v10 = at(ix + 1, iy);
	const double v01 = at(ix, iy + 1), v11 = at(ix + 1, iy + 1);
	const double v0 = v00 + ax * (v10 - v00), v1 = v01 + ax * (v11 - v01);
	gx = ((1 - ay) * (v10 - v00) + ay * (v11 - v01)) / res_;
	gy = (v1 - v0) / res_;
	return static_cast<float>(v0 + ay * (v1 - v0));
}

}  // namespace mrpt_gbaram
