#include "metric/GridValues.h"

#include <cmath>
#include <type_traits>

namespace mrpt_gbaram
{
static_assert(
	std::is_same_v<mrpt::maps::COccupancyGridMap2D::cellType, int8_t>,
	"RawCellTables assumes MRPT built with 8-bit occupancy cells");

CellState nearestState(float v)
{
	constexpr CellState all[] = {
		CellState::Empty, CellState::Unknown, CellState::Partial, CellState::Occupied};
	CellState best = CellState::Unknown;
	float bestD = 1e9f;
	for (CellState s : all)
	{
		const float d = std::abs(v - paperValue(s));
		if (d < bestD)
		{
			bestD = d;
			best = s;
		}
	}
	return best;
}

const RawCellTables& RawCellTables::instance()
{
	static const RawCellTables t;
	return t;
}

RawCellTables::RawCellTables()
{
	using G = mrpt::maps::COccupancyGridMap2D;
	for (int raw = -128; raw <= 127; raw++)
	{
		const auto r = static_cast<cell_t>(raw);
		const float v = cellToPaper(G::l2p(r));
		paper_[index(r)] = v;
		state_[index(r)] = nearestState(v);
	}
	for (CellState s :
		 {CellState::Empty, CellState::Unknown, CellState::Partial, CellState::Occupied})
	{
		const cell_t c = G::p2l(paperToCell(paperValue(s)));
		code_[static_cast<int>(s) + 1] = c;
		// The stored code must read back as the same state.
		state_[index(c)] = s;
	}
}

}  // namespace mrpt_gbaram
