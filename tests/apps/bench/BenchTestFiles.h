/* gbaram-bench tests — a scratch folder and a results.csv reader shared by
 * the bench test files. */
#pragma once

#include <TestData.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace bench_test
{
namespace fs = std::filesystem;

const std::string kSimDir =
	"/usr/share/mrpt/datasets/graphslam-engine-demos/action_observations_map/";
const std::string kIcpDir = "/usr/share/mrpt/config_files/icp-slam/";
const std::string kRbpfDir = "/usr/share/mrpt/config_files/rbpf-slam/";

struct TempDir
{
	fs::path dir = gbaram_test::makeTempDir("bench");
	~TempDir()
	{
		std::error_code ec;
		fs::remove_all(dir, ec);
	}
	std::string write(const std::string& name, const std::string& text) const
	{
		std::ofstream(dir / name, std::ios::binary) << text;
		return (dir / name).string();
	}
	std::string path(const std::string& name) const { return (dir / name).string(); }
};

/** results.csv as one map column -> field per row (fields hold no commas
 * in these tests). */
inline std::vector<std::map<std::string, std::string>> readCsv(const std::string& path)
{
	std::ifstream f(path);
	std::string line;
	std::vector<std::string> header;
	std::vector<std::map<std::string, std::string>> rows;
	auto split = [](const std::string& l) {
		std::vector<std::string> v;
		std::stringstream ss(l);
		for (std::string x; std::getline(ss, x, ',');) v.push_back(x);
		if (!l.empty() && l.back() == ',') v.push_back("");
		return v;
	};
	if (std::getline(f, line)) header = split(line);
	while (std::getline(f, line))
	{
		const auto v = split(line);
		std::map<std::string, std::string> row;
		for (std::size_t i = 0; i < header.size() && i < v.size(); i++) row[header[i]] = v[i];
		rows.push_back(row);
	}
	return rows;
}

}  // namespace bench_test
