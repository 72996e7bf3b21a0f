/* gbaram_apps — trajectory.tum. See TumTrajectory.h. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/TumTrajectory.h>

#include <charconv>
#include <cmath>

namespace gbaram_apps
{
namespace
{
void append(std::string& s, double v)
{
	char buf[64];
	const auto r = std::to_chars(buf, buf + sizeof(buf), v);
	s.append(buf, r.ptr);
}
}  // namespace

std::string tumTrajectoryText(const mrpt_gbaram::Trajectory& traj)
{
	std::string s = "# gbaram trajectory (TUM RGB-D format): timestamp tx ty tz qx qy qz qw\n";
	for (const auto& p : traj)
	{
		const double half = 0.5 * p.pose.phi;
		for (const double v : {p.t, p.pose.x, p.pose.y, 0.0, 0.0, 0.0, std::sin(half)})
		{
			append(s, v);
			s += ' ';
		}
		append(s, std::cos(half));
		s += '\n';
	}
	return s;
}

void writeTumTrajectory(const std::string& path, const mrpt_gbaram::Trajectory& traj)
{
	writeTextAtomically(path, tumTrajectoryText(traj));
}

}  // namespace gbaram_apps
