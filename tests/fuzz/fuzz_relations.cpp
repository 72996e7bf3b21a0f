/* libFuzzer harness: the evaluation's text files (RelationsFile.h): the
 * bytes as a relations file and as a ground-truth path, then the relations
 * scored against that path as gbaram-eval does. Seeds: corpus/relations. */
#include "FuzzSupport.h"

#include <gbaram_apps/io/RelationsFile.h>
#include <mrpt_gbaram/eval/RelationMetric.h>

#include <cmath>
#include <sstream>

namespace
{
void scoreAgainst(const mrpt_gbaram::Trajectory& traj)
{
	// A fixed set of relations, so a parsed path alone gets scored too.
	const std::vector<mrpt_gbaram::Relation> rels = {
		{0.0, 1.0, {1.0, 0.0, 0.1}}, {0.5, 2.5, {2.0, 0.5, -0.2}}, {1e9, 1e9 + 1, {0, 0, 0}}};
	const auto rep = mrpt_gbaram::evaluateRelations(traj, rels, 0.5);
	gbaram_fuzz::require(rep.relations == rels.size(), "evaluateRelations lost relations");
	// An error can overflow (two poses 1e308 m apart), but the statistics of
	// finite errors must be finite.
	bool finite = true;
	for (double v : rep.per_relation_trans) finite = finite && std::isfinite(v);
	for (double v : rep.per_relation_rot_deg) finite = finite && std::isfinite(v);
	if (!finite) return;
	gbaram_fuzz::require(
		std::isfinite(rep.trans_m.mean) && std::isfinite(rep.trans_m.std) &&
			std::isfinite(rep.rot_deg.mean) && std::isfinite(rep.rot_deg.std),
		"evaluateRelations: non-finite statistics of finite errors");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	const std::string text = gbaram_fuzz::asString(data, size);
	try
	{
		std::istringstream in(text);
		const auto rels = gbaram_apps::loadRelations(in, "fuzz.relations");
		for (const auto& r : rels)
			gbaram_fuzz::require(
				std::isfinite(r.t1) && std::isfinite(r.delta.phi), "non-finite relation loaded");
	}
	catch (const std::runtime_error&)
	{
	}
	try
	{
		std::istringstream in(text);
		const auto traj = gbaram_apps::loadGroundTruthPath(in, "fuzz.GT.txt");
		scoreAgainst(traj);
	}
	catch (const std::runtime_error&)
	{
	}
	return 0;
}
