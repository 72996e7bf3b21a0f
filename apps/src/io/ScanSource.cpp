/* gbaram_apps — openScanSource(): picks the reader for a file. */

#include <gbaram_apps/io/CarmenLogReader.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gbaram_apps/io/ScanSource.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
bool endsWith(const std::string& s, const std::string& suffix)
{
	return s.size() >= suffix.size() &&
		s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::unique_ptr<ScanSource> openScanSource(const std::string& path, const std::string& sensorLabel)
{
	namespace fs = std::filesystem;
	std::error_code ec;
	if (!fs::is_regular_file(path, ec))
		throw std::runtime_error("cannot open '" + path + "': no such file");

	CarmenReaderOptions carmenOpts;
	carmenOpts.sensorLabel = sensorLabel;

	// 1) By extension (case-insensitive).
	std::string name = fs::path(path).filename().string();
	std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) {
		return static_cast<char>(std::tolower(c));
	});
	if (endsWith(name, ".clf") || endsWith(name, ".clf.gz"))
		return std::make_unique<CarmenLogReader>(path, carmenOpts);
	if (endsWith(name, ".rawlog") || endsWith(name, ".rawlog.gz"))
		return std::make_unique<RawlogScanSource>(path, sensorLabel);

	// 2) By content: CARMEN logs are text with known message names; anything
	// else is tried as a rawlog, which throws "not a CARMEN log or rawlog".
	if (fs::file_size(path, ec) == 0 && !ec) throw std::runtime_error(path + ": empty file");
	if (CarmenLogReader::looksLikeCarmen(path))
		return std::make_unique<CarmenLogReader>(path, carmenOpts);
	return std::make_unique<RawlogScanSource>(path, sensorLabel);
}

}  // namespace gbaram_apps
