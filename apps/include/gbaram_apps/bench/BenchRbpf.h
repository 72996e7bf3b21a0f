/* gbaram_apps — the rbpf-slam peer of gbaram-bench: MRPT's
 * Rao-Blackwellized particle filter grid mapping
 * (mrpt::slam::CMetricMapBuilderRBPF, GMapping's family) over scans already
 * in memory, configured by an rbpf-slam INI read as MRPT's rbpf-slam
 * application reads it (CMetricMapBuilderRBPF::TConstructionOptions from
 * [MappingApplication]; the application's own output keys are not used).
 *
 * The filter's motion model is the odometry: each scan goes in with the
 * odometry increment since the previous scan as a CActionRobotMovement2D
 * (MRPT's default Gaussian motion model), as a rawlog of action /
 * sensory-frame pairs would give it to rbpf-slam. The random generator is
 * seeded with the run's seed (rbpf-slam's RANDOM_SEED), so a run repeats.
 *
 * The trajectory is the most likely particle's path at the end: the filter
 * keeps one pose per filter update (it updates every localizeLinDistance /
 * localizeAngDistance of odometry); a scan between two updates gets the
 * pose of the update before it composed with the odometry since then. */
#pragma once

#include <gbaram_apps/bench/BenchRun.h>

#include <vector>

namespace gbaram_apps
{
/** Runs rbpf-slam over `scans`. Throws std::runtime_error naming the
 * config file on a bad config, and naming the scan when a scan has no
 * odometry (the filter needs it) or odometry is off. */
BenchRunOutput runRbpfSlam(const std::vector<ScanRecord>& scans, const BenchRunSpec& spec);

}  // namespace gbaram_apps
