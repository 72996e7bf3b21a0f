// gbaram-bench microbenchmarks of whole scans through the builder: a robot
// driving laps of the simulated room (micro_world.h), tracked on a frozen
// map (localization only, issue #13) and, as the peer in the same run,
// mapping (SLAM). Counter realtime_factor_10Hz: seconds of 10 Hz data per
// second of CPU.
#include <benchmark/benchmark.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/system/COutputLogger.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include "micro_world.h"

#include <cmath>
#include <map>
#include <memory>
#include <vector>

using mrpt_gbaram::CMetricMapBuilderGBARAM;

namespace
{
constexpr double kPeriod = 0.1;	 //!< 10 Hz
constexpr std::size_t kLapScans = 300;	//!< a 2.5 m circle at 0.05 m a scan

/** One lap of a circle of 2.5 m around the room's centre, heading along
 * it; the lap closes, so the scans can be driven round and round. */
struct Lap
{
	std::vector<mrpt::obs::CObservation2DRangeScan> scans;
	std::vector<mrpt::poses::CPose2D> truth;
	explicit Lap(std::size_t beams)
	{
		const auto world = micro::room();
		for (std::size_t i = 0; i < kLapScans; i++)
		{
			const double a = 2 * M_PI * static_cast<double>(i) / kLapScans;
			truth.emplace_back(2.5 * std::cos(a), 2.5 * std::sin(a), a + M_PI / 2);
			scans.push_back(micro::scanIn(world, beams, micro::apertureFor(beams), truth.back()));
		}
	}
};

const Lap& lap(std::size_t beams)
{
	static std::map<std::size_t, std::unique_ptr<Lap>> laps;
	auto& l = laps[beams];
	if (!l) l = std::make_unique<Lap>(beams);
	return *l;
}

/** Feeds scan k (of an endless drive round the lap) to b, at time k/10 s. */
void feed(CMetricMapBuilderGBARAM& b, const Lap& l, std::size_t k)
{
	auto s = l.scans[k % kLapScans];
	s.timestamp = mrpt::Clock::fromDouble(static_cast<double>(k) * kPeriod);
	b.processScan(s);
}

/** A builder that has mapped the first lap (default parameters, seed 1). */
std::unique_ptr<CMetricMapBuilderGBARAM> mappedLap(const Lap& l)
{
	auto b = std::make_unique<CMetricMapBuilderGBARAM>(mrpt_gbaram::TGBARAMParams());
	b->setMinLoggingLevel(mrpt::system::LVL_ERROR);
	const mrpt::poses::CPosePDFGaussian x0(l.truth.front());
	b->initialize(mrpt::maps::CSimpleMap(), &x0);
	for (std::size_t k = 0; k < kLapScans; k++) feed(*b, l, k);
	return b;
}

void run(benchmark::State& st, bool localize)
{
	const Lap& l = lap(static_cast<std::size_t>(st.range(0)));
	auto b = mappedLap(l);
	if (localize)
	{
		b->setLocalizationOnly(true);
		b->relocalize(b->currentPose());
	}
	std::size_t k = kLapScans;
	for (auto _ : st) feed(*b, l, k++);
	const auto& last = l.truth[(k - 1) % kLapScans];
	const auto p = b->currentPose();
	// A benchmark of a robot that is lost measures the wrong thing.
	if (std::hypot(p.x - last.x(), p.y - last.y()) > 0.2)
		st.SkipWithError("the tracked pose left the truth by more than 0.2 m");
	st.counters["realtime_factor_10Hz"] = benchmark::Counter(
		kPeriod * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
	st.SetLabel(localize ? "localization on a frozen map" : "SLAM (the peer)");
}
}  // namespace

/** One scan tracked on a frozen map (setLocalizationOnly, relocalize(pose)). */
static void BM_LocalizeScan(benchmark::State& st)
{
	run(st, true);
}
BENCHMARK(BM_LocalizeScan)->Arg(180)->Arg(1081)->Unit(benchmark::kMillisecond);

/** The peer: one scan mapped by the same builder (SLAM, no loop closure). */
static void BM_MapScan(benchmark::State& st)
{
	run(st, false);
}
BENCHMARK(BM_MapScan)->Arg(180)->Arg(1081)->Unit(benchmark::kMillisecond);
