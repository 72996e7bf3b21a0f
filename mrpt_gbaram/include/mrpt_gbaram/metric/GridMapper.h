/* mrpt_gbaram — the metric map: an MRPT occupancy grid updated either by
 * the paper's Table I (Algorithm 1) or by MRPT's own Bayesian insertion,
 * with the match field that the fitness reads kept in step. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cstddef>
#include <memory>
#include <stdexcept>

namespace mrpt_gbaram
{
class MatchField;  // internal (src/metric/MatchField.h)
struct ScanExtent;	// internal (src/metric/TableIUpdate.h)

enum class GridUpdateMode
{
	TableI,	 //!< Algorithm 1 / Table I (ternary + partial states)
	Bayes  //!< MRPT's log-odds insertion (COccupancyGridMap2D::insertObservation)
};
enum class FitnessMode
{
	Paper,	//!< eq. 6 on the grid's paper values
	Field  //!< eq. 6 on the smoothed match field
};

/** Grid and fitness options. INI section [GRID]. */
struct TGridOptions : public mrpt::config::CLoadableOptions
{
	/** Finest cell size validate() accepts [m]. */
	static constexpr double kMinResolution = 0.005;
	/** Largest field_sigma / resolution validate() accepts. */
	static constexpr double kMaxSigmaCells = 100;

	double resolution = 0.05;  //!< cell size [m]
	GridUpdateMode grid_update = GridUpdateMode::Bayes;
	/** Algorithm 1 samples per metre along a beam (alpha_Res); 0: one per
	 * cell (1 / resolution). */
	double alpha_res = 0;
	FitnessMode fitness = FitnessMode::Field;
	double field_sigma = 0.15;	//!< match-field Gaussian std [m]
	/** A cell stamps the match field once its paper value reaches this
	 * (Table I: 0.5 partial, 1 occupied; Bayes: any value in (0, 1]). */
	double field_min_value = 0.6;
	/** Stamp the field scaled by the cell's paper value (and re-stamp as
	 * it grows), instead of with a flat 1. */
	bool field_weighted = false;
	/** Rebuild the match field from the grid every this many insertions, so
	 * cells the grid has since cleared (people, smeared walls) stop
	 * attracting scans. 0: never (stamps are permanent). */
	unsigned field_rebuild_every = 0;
	/** A stamped cell whose paper value falls below this (the grid has seen
	 * through it more often than it was hit: a person who walked on) is
	 * erased from the match field at once, so moving objects leave no trail
	 * the matcher follows. In [-1, field_min_value); -1 (the default):
	 * never erase. 0 erases a cell once it has been seen through about as
	 * often as it was hit (issue #10); it is not the default because it
	 * made some seeds of the public logs worse. */
	double field_erase_below = -1.0;
	/** A cell stamps the match field only once this many insertions (scans
	 * inserted from different poses) have hit it, so that what was there
	 * for one scan (a person walking, a one-scan map's sparse far hits)
	 * does not attract the next ones. The first insertion, which starts
	 * the map, stamps at once. 1: every hit cell stamps at once (the
	 * paper's behaviour). In [1, 255]. Costs one byte per cell when > 1,
	 * not counted by gridBytes(). */
	unsigned field_confirm_hits = 1;
	/** Bayes mode: MRPT's maxDistanceInsertion [m] and
	 * maxOccupancyUpdateCertainty. */
	double max_insert_range = 50.0;
	double occupancy_certainty = 0.65;
	/** Bayes mode: MRPT's maxFreenessUpdateCertainty, how far one ray
	 * moves a cell it crosses towards free; 0 (the default): as
	 * occupancy_certainty. Lower, a pass that drifted erases fewer of the
	 * walls it looks across. 0 or in (0.5, 1). 0.6 helps mapping without
	 * odometry and hurts it with odometry (docs/ACCURACY.md), so it is
	 * off. */
	double freeness_certainty = 0.0;
	/** Beams shorter than this are ignored (robot body) [m]. */
	double min_range = 0.05;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void validate() const;
};

class GridMapper
{
   public:
	/** Thrown by insert() when the grid would grow past the memory limit;
	 * the grid is left as it was. One line, for the user. */
	struct MemoryLimitExceeded : std::runtime_error
	{
		using std::runtime_error::runtime_error;
	};
	/** Memory per grid cell [bytes], for the limits: the MRPT grid (1), the
	 * match field (float + stamp byte: 5), both again while the grid is
	 * copied into its grown size, and the images written at the end. */
	static constexpr double kBytesPerCell = 12;
	/** What a grid of `cells` cells costs, with its match field [bytes]. */
	static double gridBytes(double cells) { return cells * kBytesPerCell; }

	explicit GridMapper(const TGridOptions& o = {});
	~GridMapper();
	/** Copies share the grid (a Ptr) and own a copy of the match field. */
	GridMapper(const GridMapper& o);
	GridMapper& operator=(const GridMapper& o);
	GridMapper(GridMapper&&) noexcept;
	GridMapper& operator=(GridMapper&&) noexcept;

	/** Empties the grid (a small unknown grid around the origin). */
	void clear();
	/** Sets options; clears the map. */
	void setOptions(const TGridOptions& o);
	const TGridOptions& options() const { return opts_; }

	/** Limit on the grid's memory (gridBytes()) [bytes]; 0: none (default). */
	void setMemoryLimit(double bytes) { memory_limit_ = bytes; }

	/** Inserts a scan (its valid beams `beams`) taken at `pose`. Throws
	 * MemoryLimitExceeded, before changing anything, if the grid would have
	 * to grow past the memory limit. */
	void insert(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams,
		const mrpt::math::TPose2D& pose);

	/** Fitness (eq. 6) of the beams at `pose`, in the configured mode. */
	double fitness(const ScanBeams& beams, const mrpt::math::TPose2D& pose) const;
	/** Bilinear match-field fitness and its gradient (Field mode only). */
	double fitnessWithGradient(
		const ScanBeams& beams, const mrpt::math::TPose2D& pose, double grad[3]) const;
	/** Highest fitness a scan of n beams can reach. */
	static double maxFitness(std::size_t n) { return static_cast<double>(n); }

	/** Re-stamps the whole match field from the grid, stamping cells whose
	 * paper value reaches `min_value`. */
	void rebuildField(float min_value);

	/** Replaces the grid (e.g. loaded from disk) and rebuilds the field. */
	void setGrid(const mrpt::maps::COccupancyGridMap2D& g);
	/** As setGrid() with an all-unknown grid over [x0, x1] x [y0, y1] at the
	 * options' resolution, but in the grid's and field's own memory when no
	 * copy shares the grid: no allocation, no page faults (LocalSubmap
	 * restarts a grid every few insertions). */
	void resetEmpty(float x0, float x1, float y0, float y1);

	const mrpt::maps::COccupancyGridMap2D& grid() const { return *grid_; }
	mrpt::maps::COccupancyGridMap2D::Ptr gridPtr() const { return grid_; }
	const MatchField& field() const { return *field_; }
	std::size_t insertedScans() const { return inserted_; }
	/** Cells erased from the match field so far (field_erase_below). */
	std::size_t fieldErased() const { return field_erased_; }

   private:
	void stampEndpoints(const ScanBeams& beams, const mrpt::math::TPose2D& p);
	void eraseSeenThrough(const ScanBeams& beams, const mrpt::math::TPose2D& p);
	void checkGrowth(const ScanExtent& extent) const;

	TGridOptions opts_;
	mrpt::maps::COccupancyGridMap2D::Ptr grid_;
	std::unique_ptr<MatchField> field_;
	std::size_t inserted_ = 0;
	std::size_t field_erased_ = 0;
	double memory_limit_ = 0;
};

/** The copy of a scan handed to MRPT's grid insertion: beam spacing
 * corrected for MRPT 2.5's aperture / N convention, and every beam that
 * makeScanBeams() would drop marked invalid. */
mrpt::obs::CObservation2DRangeScan mrptInsertionCopy(
	const mrpt::obs::CObservation2DRangeScan& scan, double min_range);

/** A reference map made of points (world frame): a grid whose cells under
 * the points are occupied, the rest unknown, with its match field. Used to
 * match against a points map (CSSGAMatcher) or a loop-closure submap. */
GridMapper makePointsReference(
	const float* xs, const float* ys, std::size_t n, const TGridOptions& opts, float margin = 1.0f);

}  // namespace mrpt_gbaram
