/* mrpt_gbaram — a smoothed fitness field kept beside the occupancy grid.
 *
 * A literal eq. 6 scores a beam endpoint only when it lands exactly on an
 * occupied cell, which gives the SSGA a fitness landscape one cell wide: on
 * sparse 5 Hz logs the robot loses track. The match field replaces the cell
 * value by a Gaussian of the distance to the nearest occupied cell (a
 * likelihood field), so a candidate a few cells off still scores, and the
 * landscape has a basin the GA and the local refinement can descend.
 * It is updated incrementally: each cell that becomes occupied stamps its
 * kernel once (max-combined), and a stamped cell the grid has since seen
 * through (a person who walked on) is un-stamped: the field around it is
 * recomputed from the stamps that remain. The field has the grid's own
 * geometry and is re-laid out when the grid grows. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cstdint>
#include <vector>

namespace mrpt_gbaram
{
class MatchField
{
   public:
	/** sigma: the Gaussian's std [m]; the kernel reaches 3 sigma. */
	explicit MatchField(double sigma = 0.1);

	/** Sets the kernel width; clears the field. */
	void setSigma(double sigma);
	double sigma() const { return sigma_; }

	/** Adopts the grid's geometry, keeping values already stamped. */
	void syncGeometry(const mrpt::maps::COccupancyGridMap2D& grid);
	/** Adopts the grid's geometry, empty: nothing stamped, no hits. Keeps
	 * its memory when the size does not grow (a fresh local submap). */
	void reset(const mrpt::maps::COccupancyGridMap2D& grid);

	/** Stamps the kernel around grid cell (cx, cy), scaled by `weight` in
	 * (0, 1] (how sure the grid is that the cell is occupied). A cell is
	 * re-stamped only when its weight has grown, so walls seen many times
	 * outweigh a ghost seen once. */
	void stamp(int cx, int cy, float weight = 1.0f);

	/** Removes the stamp of cell (cx, cy), if any, and recomputes the field
	 * within the kernel's reach from the stamps that remain, so that it is
	 * exactly what stamping those alone gives. Returns whether a stamp was
	 * removed. Costs about (stamps nearby) x (kernel size). */
	bool unstamp(int cx, int cy);
	/** Whether cell (cx, cy) is stamped (false outside). */
	bool stamped(int cx, int cy) const
	{
		if (cx < 0 || cy < 0 || cx >= sx_ || cy >= sy_) return false;
		return stamped_[static_cast<std::size_t>(cx + cy * sx_)] != 0;
	}

	/** Starts keeping, per cell, how many insertions have hit it (for
	 * [GRID] field_confirm_hits); off until called, to save the memory. */
	void enableHitCounts();
	/** One more insertion hit cell (cx, cy): returns its new count
	 * (saturating at 255), or 1 with `restart` (the count starts again);
	 * 0 outside or when counts are off. */
	unsigned addHit(int cx, int cy, bool restart = false);

	/** Clears and re-stamps every cell of `grid` whose paper value is at
	 * least `min_paper_value` (e.g. 0.5: partially occupied or occupied). */
	void rebuildFrom(const mrpt::maps::COccupancyGridMap2D& grid, float min_paper_value);

	/** Field value at cell (cx, cy); 0 outside. */
	float at(int cx, int cy) const
	{
		if (cx < 0 || cy < 0 || cx >= sx_ || cy >= sy_) return 0.0f;
		return data_[static_cast<std::size_t>(cx + cy * sx_)];
	}
	/** Bilinear interpolation at world (x, y), with the gradient. */
	float bilinear(double x, double y, double& gx, double& gy) const;

	int sizeX() const { return sx_; }
	int sizeY() const { return sy_; }
	double xMin() const { return x0_; }
	double yMin() const { return y0_; }
	double resolution() const { return res_; }
	const float* data() const { return data_.data(); }
	std::size_t stampedCount() const { return stamped_count_; }

   private:
	struct KernelCell
	{
		int dx, dy;
		float v;
	};
	void buildKernel();
	/** Max-combines the kernel of a stamp of weight w at (cx, cy) into the
	 * cells of the box [x0, x1] x [y0, y1] only. */
	void stampInto(int cx, int cy, float w, int x0, int x1, int y0, int y1);

	double sigma_;
	double x0_ = 0, y0_ = 0, res_ = 0;
	int sx_ = 0, sy_ = 0;
	std::vector<float> data_;
	std::vector<uint8_t> stamped_;	//!< weight last stamped, x 255
	std::vector<uint8_t> hits_;	 //!< insertions that hit the cell (if enabled)
	bool hit_counts_ = false;
	std::vector<KernelCell> kernel_;
	int kernel_radius_ = 0;	 //!< cells
	std::size_t stamped_count_ = 0;
};

}  // namespace mrpt_gbaram
