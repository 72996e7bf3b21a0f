/* gbaram_apps — icp-slam configurations: which keys are honoured, which are
 * named as ignored. See IcpSlamConfig.h. */
#include <gbaram_apps/run/IcpSlamConfig.h>
#include <mrpt/core/bits_math.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
const std::string kApp = "MappingApplication";
const std::string kGridCreation = "MappingApplication_occupancyGrid_00_creationOpts";
const std::string kGridInsert = "MappingApplication_occupancyGrid_00_insertOpts";

std::string lower(std::string s)
{
	std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
		return static_cast<char>(std::tolower(c));
	});
	return s;
}

/** An icp-slam key that sets one of this plugin's options. */
struct Mapping
{
	std::string icpSection;
	const char* icpKey;
	const char* ourSection;
	const char* ourKey;
	bool icpWins;  //!< icp-slam's key wins over ours (else ours wins)
	bool (*valid)(double);
	const char* range;	//!< what valid() accepts, for the message
	void (*set)(mrpt_gbaram::TGBARAMParams&, double);
};

const std::vector<Mapping>& mappings()
{
	using P = mrpt_gbaram::TGBARAMParams;
	static const std::vector<Mapping> m = {
		{kApp, "insertionLinDistance", "GBARAM", "insertion_lin_distance", true,
		 [](double v) { return v >= 0; }, "must be >= 0 m",
		 [](P& p, double v) { p.builder.insertion_lin_distance = v; }},
		{kApp, "insertionAngDistance", "GBARAM", "insertion_ang_distance_deg", true,
		 [](double v) { return v >= 0; }, "must be >= 0 deg",
		 [](P& p, double v) { p.builder.insertion_ang_distance = mrpt::DEG2RAD(v); }},
		{kGridCreation, "resolution", "GRID", "resolution", false,
		 [](double v) { return v > 0 && v <= 5; }, "must be in (0, 5] m",
		 [](P& p, double v) { p.grid.resolution = v; }},
		{kGridInsert, "maxDistanceInsertion", "GRID", "max_insert_range", false,
		 [](double v) { return v > 0; }, "must be > 0 m",
		 [](P& p, double v) { p.grid.max_insert_range = v; }},
		{kGridInsert, "maxOccupancyUpdateCertainty", "GRID", "occupancy_certainty", false,
		 [](double v) { return v > 0.5 && v < 1; }, "must be in (0.5, 1)",
		 [](P& p, double v) { p.grid.occupancy_certainty = v; }},
		{kGridInsert, "maxFreenessUpdateCertainty", "GRID", "freeness_certainty", false,
		 [](double v) { return v == 0 || (v > 0.5 && v < 1); }, "must be 0 or in (0.5, 1)",
		 [](P& p, double v) { p.grid.freeness_certainty = v; }},
	};
	return m;
}

/** icp-slam's [MappingApplication] keys that have no meaning here. */
const std::set<std::string> kIgnoredAppKeys = {
	"log_frequency",
	"save_pose_log",
	"camera_3dscene_follows_robot",
	"show_progress_3d_real_time",
	"show_progress_3d_real_time_delay_ms",
	"show_laser_scans_3d",
	"localizationlindistance",
	"localizationangdistance",
	"minicpgoodnesstoaccept",
	"likelihoodmapselection"};

/** The grid-00 sections are read when occupancyGrid_count is 1 or more, or
 * not given. */
bool gridSectionsUsed(const mrpt::config::CConfigFileBase& ini)
{
	return !ini.keyExists(kApp, "occupancyGrid_count") ||
		ini.read_int(kApp, "occupancyGrid_count", 0) >= 1;
}

bool mappingApplies(const mrpt::config::CConfigFileBase& ini, const Mapping& m)
{
	return (m.icpSection == kApp || gridSectionsUsed(ini)) && ini.keyExists(m.icpSection, m.icpKey);
}

std::vector<std::string> keysOf(const mrpt::config::CConfigFileBase& ini, const std::string& s)
{
	std::vector<std::string> keys;
	ini.getAllKeys(s, keys);
	return keys;
}

std::string joined(const std::vector<std::string>& items, const std::string& sep = ", ")
{
	std::string out;
	for (const auto& i : items) out += (out.empty() ? "" : sep) + i;
	return out;
}

/** How a [MappingApplication] key shows in the ignored list, or nullopt when
 * it is honoured or not an icp-slam key. */
std::optional<std::string> ignoredAppKey(
	const mrpt::config::CConfigFileBase& ini, const std::string& key)
{
	const std::string k = lower(key);
	const std::string value = ini.read_string(kApp, key, "");
	if (kIgnoredAppKeys.count(k)) return key;
	if (k == "save_3d_scene" || k == "matchagainstthegrid")
		return ini.read_bool(kApp, key, true) ? std::nullopt
											  : std::optional<std::string>(key + "=" + value);
	if (k == "occupancygrid_count")
		return ini.read_int(kApp, key, 1) == 1 ? std::nullopt
											   : std::optional<std::string>(key + "=" + value);
	const std::string suffix = "_count";
	if (k.size() > suffix.size() && k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0)
		return ini.read_int(kApp, key, 0) == 0 ? std::nullopt
											   : std::optional<std::string>(key + "=" + value);
	return std::nullopt;
}

/** The ignored-list item of one MappingApplication_* section, or "". */
std::string ignoredMapSection(const mrpt::config::CConfigFileBase& ini, const std::string& sec)
{
	const auto keys = keysOf(ini, sec);
	if (keys.empty()) return "";
	const bool grid00 = sec == kGridCreation || sec == kGridInsert;
	if (grid00 && gridSectionsUsed(ini))
	{
		std::vector<std::string> left;
		for (const auto& k : keys)
		{
			bool honoured = false;
			for (const auto& m : mappings())
				honoured = honoured || (m.icpSection == sec && lower(k) == lower(m.icpKey));
			if (!honoured) left.push_back(k);
		}
		return left.empty() ? "" : "[" + sec + "] " + joined(left);
	}
	const std::string n = keys.size() == 1 ? "its 1 key"
										   : "all " + std::to_string(keys.size()) + " keys";
	std::string why = "the map is one occupancy grid";
	if (grid00) why = "occupancyGrid_count = 0";
	if (sec == "MappingApplication_occupancyGrid_00_likelihoodOpts")
		why = "the SSGA's fitness replaces the likelihood";
	return "[" + sec + "] (" + n + "; " + why + ")";
}

/** The strict number in `text`, or NaN. */
double number(const std::string& text)
{
	try
	{
		std::size_t used = 0;
		const double v = std::stod(text, &used);
		return used == text.size() && std::isfinite(v) ? v : NAN;
	}
	catch (const std::exception&)
	{
		return NAN;
	}
}
}  // namespace

std::vector<IcpSlamValue> applyIcpSlamKeys(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName,
	mrpt_gbaram::TGBARAMParams& params)
{
	std::vector<IcpSlamValue> used;
	for (const auto& m : mappings())
	{
		if (!mappingApplies(ini, m)) continue;
		if (!m.icpWins && ini.keyExists(m.ourSection, m.ourKey)) continue;
		const std::string text = ini.read_string(m.icpSection, m.icpKey, "");
		const double v = number(text);
		const std::string where = iniName + ": [" + m.icpSection + "] " + m.icpKey + ": ";
		if (std::isnan(v)) throw std::runtime_error(where + "'" + text + "' is not a number");
		if (!m.valid(v)) throw std::runtime_error(where + m.range + ", got " + text);
		m.set(params, v);
		used.push_back({m.ourSection, m.ourKey, text});
	}
	return used;
}

std::vector<std::string> icpSlamWarnings(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName)
{
	std::vector<std::string> warnings;
	for (const auto& m : mappings())
	{
		if (!mappingApplies(ini, m) || !ini.keyExists(m.ourSection, m.ourKey)) continue;
		const std::string icp = "[" + m.icpSection + "] " + m.icpKey + " = " +
			ini.read_string(m.icpSection, m.icpKey, "");
		const std::string ours = std::string("[") + m.ourSection + "] " + m.ourKey + " = " +
			ini.read_string(m.ourSection, m.ourKey, "");
		warnings.push_back(
			iniName + ": " +
			(m.icpWins ? icp + " wins over " + ours + " (as in icp-slam)"
					   : ours + " wins over " + icp));
	}
	std::vector<std::string> items;
	if (const auto icp = keysOf(ini, "ICP"); !icp.empty())
		items.push_back(
			"[ICP] (" +
			(icp.size() == 1 ? std::string("its 1 key")
							 : "all " + std::to_string(icp.size()) + " keys") +
			"; SSGA replaces ICP)");
	std::vector<std::string> app;
	for (const auto& k : keysOf(ini, kApp))
		if (const auto item = ignoredAppKey(ini, k)) app.push_back(*item);
	if (!app.empty()) items.push_back("[" + kApp + "] " + joined(app));
	std::vector<std::string> sections;
	ini.getAllSections(sections);
	for (const auto& s : sections)
		if (s.rfind(kApp + "_", 0) == 0)
			if (auto item = ignoredMapSection(ini, s); !item.empty()) items.push_back(item);
	if (!items.empty()) warnings.push_back(iniName + ": icp-slam keys ignored: " + joined(items));
	return warnings;
}

bool isIcpSlamAppKey(const std::string& lowerKey)
{
	static const std::set<std::string> honoured = {
		"insertionlindistance", "insertionangdistance", "save_3d_scene", "matchagainstthegrid"};
	const std::string suffix = "_count";
	const std::string& k = lowerKey;
	return honoured.count(k) || kIgnoredAppKeys.count(k) ||
		(k.size() > suffix.size() &&
		 k.compare(k.size() - suffix.size(), suffix.size(), suffix) == 0);
}

}  // namespace gbaram_apps
