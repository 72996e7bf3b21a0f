#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt/core/format.h>
#include <mrpt/poses/CPose3D.h>
#include "metric/Fitness.h"
#include <mrpt_gbaram/metric/GridMapper.h>
#include "metric/GridValues.h"
#include "metric/MatchField.h"
#include "metric/TableIUpdate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
void TGridOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	resolution = options::readNumber(c, s, "resolution", resolution);
	const std::string gu = c.read_string(
		s, "grid_update", grid_update == GridUpdateMode::Bayes ? "bayes" : "table1");
	if (gu == "bayes")
		grid_update = GridUpdateMode::Bayes;
	else if (gu == "table1")
		grid_update = GridUpdateMode::TableI;
	else
		throw std::invalid_argument(
			"[" + s + "] grid_update: '" + gu + "' is not 'table1' or 'bayes'");
	alpha_res = options::readNumber(c, s, "alpha_res", alpha_res);
	const std::string fm = c.read_string(
		s, "fitness", fitness == FitnessMode::Field ? "field" : "paper");
	if (fm == "field")
		fitness = FitnessMode::Field;
	else if (fm == "paper")
		fitness = FitnessMode::Paper;
	else
		throw std::invalid_argument("[" + s + "] fitness: '" + fm + "' is not 'paper' or 'field'");
	field_sigma = options::readNumber(c, s, "field_sigma", field_sigma);
	field_min_value = options::readNumber(c, s, "field_min_value", field_min_value);
	field_weighted = c.read_bool(s, "field_weighted", field_weighted);
	field_rebuild_every = options::readWhole(c, s, "field_rebuild_every", field_rebuild_every);
	field_erase_below = options::readNumber(c, s, "field_erase_below", field_erase_below);
	field_confirm_hits = options::readWhole(c, s, "field_confirm_hits", field_confirm_hits);
	max_insert_range = options::readNumber(c, s, "max_insert_range", max_insert_range);
	occupancy_certainty = options::readNumber(c, s, "occupancy_certainty", occupancy_certainty);
	freeness_certainty = options::readNumber(c, s, "freeness_certainty", freeness_certainty);
	min_range = options::readNumber(c, s, "min_range", min_range);
	validate();
}

void TGridOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(s, "resolution", resolution, np, vp, "Grid cell size [m]");
	c.write(
		s, "grid_update", std::string(grid_update == GridUpdateMode::Bayes ? "bayes" : "table1"),
		np, vp, "table1 (paper, Algorithm 1) | bayes (MRPT log-odds)");
	c.write(s, "alpha_res", alpha_res, np, vp, "Algorithm 1 samples per metre (0: 1/resolution)");
	c.write(
		s, "fitness", std::string(fitness == FitnessMode::Field ? "field" : "paper"), np, vp,
		"paper (eq. 6 on cell values) | field (eq. 6 on smoothed field)");
	c.write(s, "field_sigma", field_sigma, np, vp, "Match field Gaussian std [m]");
	c.write(
		s, "field_min_value", field_min_value, np, vp,
		"Paper value at which a cell stamps the match field (0,1]");
	c.write(
		s, "field_weighted", field_weighted, np, vp,
		"Stamp the field scaled by the cell's occupancy (true) or flat (false)");
	c.write(
		s, "field_rebuild_every", field_rebuild_every, np, vp,
		"Rebuild the match field from the grid every N insertions (0: never)");
	c.write(
		s, "field_erase_below", field_erase_below, np, vp,
		"Paper value below which a seen-through cell leaves the field (-1: never)");
	c.write(
		s, "field_confirm_hits", field_confirm_hits, np, vp,
		"A cell stamps the field once hit by this many insertions (1: at once)");
	c.write(
		s, "max_insert_range", max_insert_range, np, vp,
		"bayes: beams inserted up to this range [m]");
	c.write(
		s, "occupancy_certainty", occupancy_certainty, np, vp,
		"bayes: MRPT maxOccupancyUpdateCertainty (0.5,1)");
	c.write(
		s, "freeness_certainty", freeness_certainty, np, vp,
		"bayes: MRPT maxFreenessUpdateCertainty, 0 or (0.5,1) (0: as occupancy_certainty)");
	c.write(s, "min_range", min_range, np, vp, "Shorter beams ignored [m]");
}

void TGridOptions::validate() const
{
	using options::requireIn;
	const std::string S = "GRID";
	// 5 mm cells: finer than any 2D laser's accuracy (Hokuyo UTM: 3 cm);
	// the initial 10 m x 10 m grid is then 4 M cells, and a map 100 km
	// across (the readers' pose bound) still indexes cells with an int.
	requireIn(S, "resolution", resolution, kMinResolution, 5, "m");
	// Algorithm 1 samples: one per millimetre at most (80 m beams, 1081
	// beams: 9e7 samples per scan).
	requireIn(S, "alpha_res", alpha_res, 0, 1000, "samples/m");
	if (!(field_sigma > 0 && field_sigma <= 2))
		throw std::invalid_argument("[GRID] field_sigma: must be in (0, 2] m");
	// The match-field kernel reaches 3 sigma: at most 300 cells, i.e. a
	// kernel of ~280 000 cells stamped per occupied cell.
	if (field_sigma > kMaxSigmaCells * resolution)
		throw std::invalid_argument(mrpt::format(
			"[GRID] field_sigma: must be at most %g x resolution (%g m), got %g m", kMaxSigmaCells,
			kMaxSigmaCells * resolution, field_sigma));
	if (!(field_min_value > 0 && field_min_value <= 1))
		throw std::invalid_argument("[GRID] field_min_value: must be in (0, 1]");
	requireIn(S, "field_rebuild_every", field_rebuild_every, 0, 1e6);
	if (!(field_erase_below >= -1 && field_erase_below < field_min_value))
		throw std::invalid_argument(mrpt::format(
			"[GRID] field_erase_below: must be in [-1, field_min_value = %g), got %g",
			field_min_value, field_erase_below));
	requireIn(S, "field_confirm_hits", field_confirm_hits, 1, 255);
	if (!(max_insert_range > 0 && max_insert_range <= 1000))
		throw std::invalid_argument("[GRID] max_insert_range: must be in (0, 1000] m");
	if (!(occupancy_certainty > 0.5 && occupancy_certainty < 1))
		throw std::invalid_argument("[GRID] occupancy_certainty: must be in (0.5, 1)");
	if (!(freeness_certainty == 0 || (freeness_certainty > 0.5 && freeness_certainty < 1)))
		throw std::invalid_argument("[GRID] freeness_certainty: must be 0 or in (0.5, 1)");
	requireIn(S, "min_range", min_range, 0, 1000, "m");
}

mrpt::obs::CObservation2DRangeScan mrptInsertionCopy(
	const mrpt::obs::CObservation2DRangeScan& scan, double min_range)
{
	mrpt::obs::CObservation2DRangeScan c = scan;
	// MRPT 2.5's COccupancyGridMap2D::insertObservation() spaces the N beams
	// aperture / N apart from -aperture / 2, while getScanAngle(), the
	// simulator and every driver use aperture / (N - 1). Uncorrected, each
	// inserted scan is squeezed by one beam step and the matcher turns a
	// little every scan (measured: -0.07 deg per scan). Widen the aperture
	// and turn the sensor so that MRPT draws every beam where it really is.
	const std::size_t n = c.getScanSize();
	if (n >= 2)
	{
		const double step = c.aperture / static_cast<double>(n - 1);
		c.aperture = static_cast<float>(step * static_cast<double>(n));
		const double shift = (c.rightToLeft ? 0.5 : -0.5) * step;
		auto sp = c.sensorPose;
		sp.setYawPitchRoll(sp.yaw() + shift, sp.pitch(), sp.roll());
		c.sensorPose = sp;
	}
	// MRPT's insertion trusts the validity flags: mark every beam that
	// makeScanBeams() drops (NaN, <= 0, shorter than min_range) invalid.
	for (std::size_t i = 0; i < n; i++)
	{
		const float r = c.getScanRange(i);
		if (!std::isfinite(r) || r <= 0.0f || r < static_cast<float>(min_range))
			c.setScanRangeValidity(i, false);
	}
	return c;
}

GridMapper::GridMapper(const TGridOptions& o) : opts_(o)
{
	clear();
}
GridMapper::~GridMapper() = default;
GridMapper::GridMapper(GridMapper&&) noexcept = default;
GridMapper& GridMapper::operator=(GridMapper&&) noexcept = default;
GridMapper::GridMapper(const GridMapper& o)
	: opts_(o.opts_),
	  grid_(o.grid_),
	  field_(std::make_unique<MatchField>(*o.field_)),
	  inserted_(o.inserted_),
	  field_erased_(o.field_erased_),
	  memory_limit_(o.memory_limit_)
{
}
GridMapper& GridMapper::operator=(const GridMapper& o)
{
	if (this != &o) *this = GridMapper(o);
	return *this;
}

void GridMapper::rebuildField(float min_value)
{
	field_->rebuildFrom(*grid_, min_value);
}

void GridMapper::setOptions(const TGridOptions& o)
{
	o.validate();
	opts_ = o;
	clear();
}

void GridMapper::clear()
{
	const float r = static_cast<float>(opts_.resolution);
	grid_ = mrpt::maps::COccupancyGridMap2D::Create(-5.0f, 5.0f, -5.0f, 5.0f, r);
	auto& io = grid_->insertionOptions;
	io.maxDistanceInsertion = static_cast<float>(opts_.max_insert_range);
	io.maxOccupancyUpdateCertainty = static_cast<float>(opts_.occupancy_certainty);
	io.maxFreenessUpdateCertainty = static_cast<float>(opts_.freeness_certainty);
	io.considerInvalidRangesAsFreeSpace = false;
	field_ = std::make_unique<MatchField>(opts_.field_sigma);
	field_->syncGeometry(*grid_);
	inserted_ = 0;
	field_erased_ = 0;
}

void GridMapper::setGrid(const mrpt::maps::COccupancyGridMap2D& g)
{
	const auto io = grid_->insertionOptions;
	grid_ = mrpt::maps::COccupancyGridMap2D::Create(g);
	grid_->insertionOptions = io;
	field_ = std::make_unique<MatchField>(opts_.field_sigma);
	field_->rebuildFrom(*grid_, static_cast<float>(opts_.field_min_value));
}

void GridMapper::resetEmpty(float x0, float x1, float y0, float y1)
{
	const float r = static_cast<float>(opts_.resolution);
	if (grid_.use_count() == 1 && grid_->getResolution() == r)
		grid_->setSize(x0, x1, y0, y1, r, 0.5f);
	else
	{
		const auto io = grid_->insertionOptions;
		grid_ = mrpt::maps::COccupancyGridMap2D::Create(x0, x1, y0, y1, r);
		grid_->insertionOptions = io;
	}
	if (!field_) field_ = std::make_unique<MatchField>(opts_.field_sigma);
	field_->reset(*grid_);
}

void GridMapper::checkGrowth(const ScanExtent& e) const
{
	if (memory_limit_ <= 0) return;
	const double x0 = e.x0, x1 = e.x1, y0 = e.y0, y1 = e.y1;
	const auto& g = *grid_;
	if (x0 >= g.getXMin() && x1 <= g.getXMax() && y0 >= g.getYMin() && y1 <= g.getYMax()) return;
	// MRPT grows a grid with a margin of a few metres: count 5 m per side.
	constexpr double kMargin = 5.0;
	const double w = std::max<double>(x1 + kMargin, g.getXMax()) -
		std::min<double>(x0 - kMargin, g.getXMin());
	const double h = std::max<double>(y1 + kMargin, g.getYMax()) -
		std::min<double>(y0 - kMargin, g.getYMin());
	const double res = g.getResolution();
	const double bytes = gridBytes(std::ceil(w / res) * std::ceil(h / res));
	if (bytes <= memory_limit_) return;
	throw MemoryLimitExceeded(mrpt::format(
		"the map would grow to %.0f m x %.0f m (%.0f MiB at [GRID] resolution = %g m), over "
		"[GBARAM] memory_limit_mb = %.0f",
		w, h, bytes / 1048576.0, res, memory_limit_ / 1048576.0));
}

void GridMapper::insert(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose)
{
	const ScanExtent extent = scanExtent(beams, pose);
	if (!beams.empty()) checkGrowth(extent);
	if (opts_.grid_update == GridUpdateMode::TableI)
	{
		const double ar = opts_.alpha_res > 0 ? opts_.alpha_res : 1.0 / opts_.resolution;
		insertScanTableI(*grid_, beams, pose, ar, extent);
	}
	else
	{
		grid_->insertObservation(
			mrptInsertionCopy(scan, opts_.min_range), mrpt::poses::CPose3D(pose));
	}
	inserted_++;
	if (opts_.field_rebuild_every > 0 && inserted_ % opts_.field_rebuild_every == 0)
		field_->rebuildFrom(*grid_, static_cast<float>(opts_.field_min_value));
	else
	{
		field_->syncGeometry(*grid_);
		if (opts_.field_erase_below > -1) eraseSeenThrough(beams, pose);
		stampEndpoints(beams, pose);
	}
}

void GridMapper::stampEndpoints(const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	const auto& lut = RawCellTables::instance();
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	const float minV = static_cast<float>(opts_.field_min_value);
	const int sx = static_cast<int>(grid_->getSizeX()), sy = static_cast<int>(grid_->getSizeY());
	// With field_confirm_hits > 1, a cell stamps once that many insertions
	// have hit it (each insertion counted once per cell) since the grid
	// last held it free (a person's path, walked again on the next lap,
	// starts again); the first insertion, which starts the map, stamps at
	// once.
	const bool confirm = opts_.field_confirm_hits > 1;
	std::vector<int> cells;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double wx = p.x + c * b.x[i] - s * b.y[i];
		const double wy = p.y + s * b.x[i] + c * b.y[i];
		const int cx = grid_->x2idx(wx), cy = grid_->y2idx(wy);
		if (cx < 0 || cy < 0 || cx >= sx || cy >= sy) continue;
		if (confirm)
			cells.push_back(cx + cy * sx);
		else if (const float v = lut.paper(grid_->getRow(cy)[cx]); v >= minV)
			field_->stamp(cx, cy, opts_.field_weighted ? v : 1.0f);
	}
	if (!confirm) return;
	field_->enableHitCounts();
	std::sort(cells.begin(), cells.end());
	cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
	for (const int k : cells)
	{
		const int cx = k % sx, cy = k / sx;
		const float v = lut.paper(grid_->getRow(cy)[cx]);
		const unsigned hits = field_->addHit(cx, cy, v < 0);
		if ((hits >= opts_.field_confirm_hits || inserted_ == 1) && v >= minV)
			field_->stamp(cx, cy, opts_.field_weighted ? v : 1.0f);
	}
}

void GridMapper::eraseSeenThrough(const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	const auto& lut = RawCellTables::instance();
	const auto& g = *grid_;
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	const double res = g.getResolution();
	const float below = static_cast<float>(opts_.field_erase_below);
	const double xp = p.x + c * b.sensor_x - s * b.sensor_y;
	const double yp = p.y + s * b.sensor_x + c * b.sensor_y;
	// MRPT clears the cells up to the endpoint's. Stop field_sigma (at least
	// 1.5 cells) short of it: a wall cell that a beam crosses near its end
	// (noise, grazing angles, a small pose error) is not a moving object.
	const double shortBy = std::max(1.5 * res, opts_.field_sigma);
	const double maxLen = opts_.grid_update == GridUpdateMode::Bayes ? opts_.max_insert_range : 1e9;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double dx = p.x + c * b.x[i] - s * b.y[i] - xp;
		const double dy = p.y + s * b.x[i] + c * b.y[i] - yp;
		const double len = std::hypot(dx, dy);
		const int steps = static_cast<int>((std::min(len, maxLen) - shortBy) / res);
		if (steps <= 0) continue;
		const double ux = dx / len * res, uy = dy / len * res;
		for (int j = 0; j < steps; j++)
		{
			const int cx = g.x2idx(xp + j * ux), cy = g.y2idx(yp + j * uy);
			if (!field_->stamped(cx, cy) || lut.paper(g.getRow(cy)[cx]) >= below) continue;
			field_->unstamp(cx, cy);
			field_erased_++;
		}
	}
}

double GridMapper::fitness(const ScanBeams& b, const mrpt::math::TPose2D& p) const
{
	return opts_.fitness == FitnessMode::Field ? fitnessField(*field_, b, p)
											   : fitnessPaper(*grid_, b, p);
}

double GridMapper::fitnessWithGradient(
	const ScanBeams& b, const mrpt::math::TPose2D& p, double grad[3]) const
{
	return fitnessFieldWithGradient(*field_, b, p, grad);
}

GridMapper makePointsReference(
	const float* xs, const float* ys, std::size_t n, const TGridOptions& opts, float margin)
{
	ASSERTMSG_(n > 0, "makePointsReference: no points");
	const auto [x0, x1] = std::minmax_element(xs, xs + n);
	const auto [y0, y1] = std::minmax_element(ys, ys + n);
	mrpt::maps::COccupancyGridMap2D g(
		*x0 - margin, *x1 + margin, *y0 - margin, *y1 + margin,
		static_cast<float>(opts.resolution));
	for (std::size_t i = 0; i < n; i++) g.setCell(g.x2idx(xs[i]), g.y2idx(ys[i]), 0.0f);
	GridMapper ref(opts);
	ref.setGrid(g);
	return ref;
}

}  // namespace mrpt_gbaram
