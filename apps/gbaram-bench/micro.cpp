// gbaram-bench's microbenchmark mode: Google Benchmark on the hot paths.
//   gbaram-bench [--benchmark_filter=REGEX] [--benchmark_format=console|json]
// Worlds are simulated with MRPT's laserScanSimulator (no data files).
#include <benchmark/benchmark.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>
#include "metric/Fitness.h"
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include "micro.h"
#include "micro_world.h"

#include <random>

using namespace mrpt_gbaram;

namespace
{
using micro::apertureFor;
using micro::room;
using micro::scanIn;

struct Fixture
{
	mrpt::maps::COccupancyGridMap2D world = room();
	GridMapper map;
	Fixture() { map.setGrid(world); }
};
const Fixture& fixture()
{
	static const Fixture f;
	return f;
}

}  // namespace

/** Eq. 6 on the match field: beams scored per second. */
static void BM_FitnessField(benchmark::State& st)
{
	const auto& f = fixture();
	const auto n = static_cast<std::size_t>(st.range(0));
	const ScanBeams b = makeScanBeams(scanIn(f.world, n, apertureFor(n)));
	mrpt::math::TPose2D p{0.3, -0.2, 0.1};
	for (auto _ : st)
	{
		benchmark::DoNotOptimize(fitnessField(f.map.field(), b, p));
		p.phi += 1e-7;
	}
	st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * b.size()));
}
BENCHMARK(BM_FitnessField)->Arg(180)->Arg(1081);

/** Eq. 6 literally, on the grid's cell values. */
static void BM_FitnessPaper(benchmark::State& st)
{
	const auto& f = fixture();
	const ScanBeams b = makeScanBeams(scanIn(f.world, 180, apertureFor(180)));
	mrpt::math::TPose2D p{0.3, -0.2, 0.1};
	for (auto _ : st)
	{
		benchmark::DoNotOptimize(fitnessPaper(f.map.grid(), b, p));
		p.phi += 1e-7;
	}
	st.SetItemsProcessed(static_cast<int64_t>(st.iterations() * b.size()));
}
BENCHMARK(BM_FitnessPaper);

/** One scan matched by the SSGA (default options) from a prediction off by
 * (0.1 m, -0.05 m, 3 deg). */
static void BM_SSGAScan(benchmark::State& st)
{
	const auto& f = fixture();
	const auto n = static_cast<std::size_t>(st.range(0));
	const ScanBeams b = makeScanBeams(scanIn(f.world, n, apertureFor(n)));
	const ScanMatcher m(TSSGAOptions{}, TMatcherOptions{});
	std::mt19937_64 rng(1);
	const mrpt::math::TPose2D pred{0.4, -0.25, 0.1 + 0.052};
	for (auto _ : st) benchmark::DoNotOptimize(m.match(f.map, b, pred, rng).pose);
}
BENCHMARK(BM_SSGAScan)->Arg(180)->Arg(361)->Arg(1081)->Unit(benchmark::kMillisecond);

/** One grid update (MRPT Bayesian insertion + match-field stamping). */
static void BM_GridUpdate(benchmark::State& st)
{
	const auto& f = fixture();
	const auto scan = scanIn(f.world, 180, apertureFor(180));
	const ScanBeams b = makeScanBeams(scan);
	TGridOptions o;
	o.grid_update = st.range(0) ? GridUpdateMode::TableI : GridUpdateMode::Bayes;
	GridMapper g(o);
	for (auto _ : st) g.insert(scan, b, {0.3, -0.2, 0.1});
	st.SetLabel(st.range(0) ? "table1" : "bayes");
}
BENCHMARK(BM_GridUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/** One ARAM step (learn) with N places (pose + 32-sector laser channels). */
static void BM_ARAMStep(benchmark::State& st)
{
	const auto n = static_cast<std::size_t>(st.range(0));
	BayesianARAM aram(paperARAMOptions());
	std::mt19937_64 rng(1);
	std::uniform_real_distribution<double> U(0, 1);
	// N places along a line, 1 m apart, each a distinct scan signature.
	std::vector<ARAMNode> nodes(n);
	for (std::size_t j = 0; j < n; j++)
	{
		nodes[j].channels.resize(2);
		nodes[j].channels[0].mean = {static_cast<double>(j), 0.0, 0.0};
		nodes[j].channels[0].var = {0.01, 0.01, 0.01};
		nodes[j].channels[1].mean.resize(32);
		for (auto& v : nodes[j].channels[1].mean) v = U(rng);
		nodes[j].channels[1].var.assign(32, 0.01);
		nodes[j].N = 1;
		nodes[j].prior = 1.0 / static_cast<double>(n);
	}
	aram.setNodes(nodes);
	ARAMInput x{{0.5 * static_cast<double>(n), 0.0, 0.0}, std::vector<double>(32, 0.5)};
	for (auto _ : st)
	{
		st.PauseTiming();
		aram.setNodes(nodes);
		st.ResumeTiming();
		benchmark::DoNotOptimize(aram.learn(x).winner);
	}
}
BENCHMARK(BM_ARAMStep)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);

int runMicrobenchmarks(int argc, char** argv)
{
	benchmark::Initialize(&argc, argv);
	if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;  // a usage error
	benchmark::RunSpecifiedBenchmarks();
	benchmark::Shutdown();
	return 0;
}
