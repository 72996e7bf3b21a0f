/* gbaram_apps — relations and ground truth text files.
 * See RelationsFile.h for the formats. */
#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/io/RelationsFile.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
/** Calls onRow(lineNumber, fields) for each data line (not blank, not '#'),
 * with every whitespace-separated field parsed as a finite double and the
 * field count checked against [minFields, maxFields]. */
void forEachRow(
	std::istream& in, const std::string& path, std::size_t minFields, std::size_t maxFields,
	const std::function<void(std::size_t, const std::vector<double>&)>& onRow)
{
	std::string text;
	std::vector<double> fields;
	for (std::size_t lineNo = 1; std::getline(in, text); ++lineNo)
	{
		if (!text.empty() && text.back() == '\r') text.pop_back();	// CRLF
		std::istringstream ss(text);
		std::string tok;
		fields.clear();
		while (ss >> tok)
		{
			if (fields.empty() && tok[0] == '#') break;	 // comment line
			if (fields.size() == maxFields)
				failAtLine(
					path, lineNo,
					"too many fields (expected at most " + std::to_string(maxFields) + ")");
			errno = 0;
			char* end = nullptr;
			const double v = std::strtod(tok.c_str(), &end);
			if (end == tok.c_str() || *end != '\0' || errno == ERANGE)
				failAtLine(
					path, lineNo,
					"field " + std::to_string(fields.size() + 1) + " is not a number: '" + tok +
						"'");
			if (!std::isfinite(v))
				failAtLine(
					path, lineNo,
					"field " + std::to_string(fields.size() + 1) + " is not finite: '" + tok + "'");
			fields.push_back(v);
		}
		if (fields.empty()) continue;  // blank or comment
		if (fields.size() < minFields)
			failAtLine(
				path, lineNo,
				"too few fields (" + std::to_string(fields.size()) + ", expected " +
					std::to_string(minFields) + ")");
		onRow(lineNo, fields);
	}
	if (in.bad()) throw std::runtime_error(path + ": read error");
}

/** `t x y theta ...` rows into a trajectory, time must not go backwards. */
mrpt_gbaram::Trajectory loadPoses(std::istream& in, const std::string& path, std::size_t maxFields)
{
	mrpt_gbaram::Trajectory traj;
	forEachRow(in, path, 4, maxFields, [&](std::size_t lineNo, const std::vector<double>& f) {
		if (!traj.empty() && f[0] < traj.back().t)
			failAtLine(path, lineNo, "timestamp goes backwards");
		traj.push_back({f[0], mrpt::math::TPose2D(f[1], f[2], f[3])});
	});
	return traj;
}

/** The file `path` opened for reading; "<path>: cannot open file" if not. */
std::ifstream openText(const std::string& path)
{
	std::ifstream in(path);
	if (!in) throw std::runtime_error(path + ": cannot open file");
	return in;
}
}  // namespace

std::vector<mrpt_gbaram::Relation> loadRelations(const std::string& path)
{
	std::ifstream in = openText(path);
	return loadRelations(in, path);
}

std::vector<mrpt_gbaram::Relation> loadRelations(std::istream& in, const std::string& path)
{
	std::vector<mrpt_gbaram::Relation> rels;
	forEachRow(in, path, 8, 8, [&](std::size_t, const std::vector<double>& f) {
		// t1 t2 x y z roll pitch yaw: z, roll, pitch dropped (2D).
		rels.push_back({f[0], f[1], mrpt::math::TPose2D(f[2], f[3], f[7])});
	});
	return rels;
}

mrpt_gbaram::Trajectory loadGroundTruthPath(const std::string& path)
{
	std::ifstream in = openText(path);
	return loadGroundTruthPath(in, path);
}

mrpt_gbaram::Trajectory loadGroundTruthPath(std::istream& in, const std::string& path)
{
	// Extra columns allowed and ignored; a large cap keeps forEachRow simple.
	return loadPoses(in, path, 64);
}

}  // namespace gbaram_apps
