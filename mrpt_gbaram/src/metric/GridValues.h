/* mrpt_gbaram — the paper's cell values (eq. 1) stored in an MRPT grid.
 *
 * The paper's map_0(x, y) is 1 occupied, 0.5 partially occupied, 0 unknown,
 * -1 empty. MRPT's COccupancyGridMap2D stores the probability that a cell is
 * FREE (1 free, 0.5 unknown, 0 occupied). A paper value v is stored as
 * cell = (1 - v) / 2 and read back as v = 1 - 2 * cell (docs/DESIGN.md §3), so the
 * paper grid is an ordinary MRPT grid any MRPT tool opens. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <array>
#include <cstdint>

namespace mrpt_gbaram
{
/** The four cell states of eq. 1, with their paper values. */
enum class CellState : int8_t
{
	Empty = -1,	 //!< v = -1
	Unknown = 0,  //!< v = 0
	Partial = 1,  //!< v = 0.5 (partially occupied)
	Occupied = 2  //!< v = 1
};

/** Paper value v of a state (eq. 1). */
constexpr float paperValue(CellState s)
{
	switch (s)
	{
		case CellState::Empty: return -1.0f;
		case CellState::Unknown: return 0.0f;
		case CellState::Partial: return 0.5f;
		case CellState::Occupied: return 1.0f;
	}
	return 0.0f;
}

/** Paper value v -> MRPT free probability. */
constexpr float paperToCell(float v)
{
	return 0.5f * (1.0f - v);
}
/** MRPT free probability -> paper value v. */
constexpr float cellToPaper(float pFree)
{
	return 1.0f - 2.0f * pFree;
}

/** Nearest of the four states to a paper value (cells written by MRPT's
 * Bayesian insertion hold any value in [-1, 1]). */
CellState nearestState(float v);

/** Lookup tables over MRPT's raw log-odds cell codes, so the hot loops read
 * `getRawMap()` directly without calling l2p(). */
class RawCellTables
{
   public:
	using cell_t = mrpt::maps::COccupancyGridMap2D::cellType;
	static const RawCellTables& instance();

	/** v = 1 - 2 * l2p(raw) for every raw code. */
	float paper(cell_t raw) const { return paper_[index(raw)]; }
	/** Nearest state of a raw code. */
	CellState state(cell_t raw) const { return state_[index(raw)]; }
	/** Raw code that stores a state exactly as setCell(paperToCell(v)). */
	cell_t code(CellState s) const { return code_[static_cast<int>(s) + 1]; }

   private:
	RawCellTables();
	static std::size_t index(cell_t raw)
	{
		return static_cast<std::size_t>(static_cast<int>(raw) + 128);
	}
	std::array<float, 256> paper_{};
	std::array<CellState, 256> state_{};
	std::array<cell_t, 4> code_{};
};

}  // namespace mrpt_gbaram
