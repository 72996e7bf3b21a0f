/* gbaram_apps — trajectory.txt. See TrajectoryFile.h for the format. */
#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/TrajectoryFile.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
double parseDouble(
	const std::string& path, std::size_t line, std::size_t field, const std::string& tok)
{
	errno = 0;
	char* end = nullptr;
	const double v = std::strtod(tok.c_str(), &end);
	if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
		failAtLine(
			path, line, "field " + std::to_string(field) + " is not a number: '" + tok + "'");
	if (!std::isfinite(v))
		failAtLine(path, line, "field " + std::to_string(field) + " is not finite: '" + tok + "'");
	return v;
}

long parsePlace(
	const std::string& path, std::size_t line, const std::string& tok, std::size_t places)
{
	errno = 0;
	char* end = nullptr;
	const long v = std::strtol(tok.c_str(), &end, 10);
	if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
		failAtLine(path, line, "field 5 (place) is not an integer: '" + tok + "'");
	if (v < -1 || (v >= 0 && static_cast<std::size_t>(v) >= places))
		failAtLine(
			path, line,
			"field 5: place " + tok + " is not in the topology (" + std::to_string(places) +
				" places)");
	return v;
}

/** The whitespace-separated fields of a line; none for a blank line or a
 * comment. */
void splitFields(std::string text, std::vector<std::string>& tok)
{
	if (!text.empty() && text.back() == '\r') text.pop_back();
	std::istringstream ss(text);
	tok.clear();
	for (std::string t; ss >> t;)
	{
		if (tok.empty() && t[0] == '#') break;
		tok.push_back(t);
	}
}
}  // namespace

std::string trajectoryText(const mrpt_gbaram::Trajectory& traj, const std::vector<long>* places)
{
	std::string s;
	s.reserve(traj.size() * 56);
	// %.6f of a finite double is at most ~317 chars, so this never truncates.
	char b[1400];
	for (std::size_t i = 0; i < traj.size(); i++)
	{
		const auto& p = traj[i];
		if (places && i < places->size())
			std::snprintf(
				b, sizeof(b), "%.6f %.6f %.6f %.6f %ld\n", p.t, p.pose.x, p.pose.y, p.pose.phi,
				(*places)[i]);
		else
			std::snprintf(
				b, sizeof(b), "%.6f %.6f %.6f %.6f\n", p.t, p.pose.x, p.pose.y, p.pose.phi);
		s += b;
	}
	return s;
}

void writeTrajectoryFile(
	const std::string& path, const mrpt_gbaram::Trajectory& traj, const std::vector<long>* places)
{
	writeTextAtomically(path, trajectoryText(traj, places));
}

void writeTrajectoryTxt(std::ostream& out, const mrpt_gbaram::Trajectory& traj)
{
	out << trajectoryText(traj);
}

TrajectoryFile readTrajectoryFile(const std::string& path, std::optional<std::size_t> numPlaces)
{
	std::ifstream in(path);
	if (!in) throw std::runtime_error(path + ": cannot open file");
	TrajectoryFile file;
	auto& traj = file.trajectory;
	std::string text;
	std::vector<std::string> tok;
	bool fourColumnsSeen = false;
	for (std::size_t lineNo = 1; std::getline(in, text); ++lineNo)
	{
		splitFields(text, tok);
		if (tok.empty()) continue;
		if (tok.size() < 4 || tok.size() > 5)
			failAtLine(
				path, lineNo,
				std::string(tok.size() < 4 ? "too few" : "too many") + " fields (" +
					std::to_string(tok.size()) + ", expected 't x y theta [place]')");
		double f[4];
		for (std::size_t k = 0; k < 4; k++) f[k] = parseDouble(path, lineNo, k + 1, tok[k]);
		if (!traj.empty() && f[0] < traj.back().t)
			failAtLine(path, lineNo, "timestamp goes backwards");
		if (tok.size() == 4)
			fourColumnsSeen = true;
		else if (!numPlaces)
			parseDouble(path, lineNo, 5, tok[4]);
		else if (fourColumnsSeen)
			failAtLine(path, lineNo, "5 fields after a 4-field line (places must come first)");
		else
			file.scan_places.push_back(parsePlace(path, lineNo, tok[4], *numPlaces));
		traj.push_back({f[0], mrpt::math::TPose2D(f[1], f[2], f[3])});
	}
	if (in.bad()) throw std::runtime_error(path + ": read error");
	return file;
}

mrpt_gbaram::Trajectory loadTrajectoryTxt(const std::string& path)
{
	return readTrajectoryFile(path).trajectory;
}

}  // namespace gbaram_apps
