/* gbaram_apps — gbaram-export. See ExportApp.h. */
#include <gbaram_apps/export/ExportApp.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gbaram_apps/run/CliOptions.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
AppHelp exportHelp()
{
	AppHelp h;
	h.synopsis = "gbaram-export MAPDIR --format ros|tum|3dscene|all [--format ...] [--out DIR]";
	h.description =
		"Exports a map folder written by gbaram-slam or gbaram-slam-live for tools\n"
		"outside MRPT: ROS map_server / Nav2, evo, SceneViewer3D.";
	h.footer = R"(Formats (--format may be given more than once, or as a list "ros,tum"):
  ros      map.pgm + map.yaml: ROS map_server's trinary map (0 occupied,
           254 free, 205 unknown), also read by MRPT's
           COccupancyGridMap2D::loadFromROSMapServerYAML; needs grid.gridmap.gz
  tum      trajectory.tum: TUM RGB-D trajectory (timestamp tx ty tz qx qy qz
           qw), for `evo_traj tum trajectory.tum --plot`; needs trajectory.txt
  3dscene  map.3Dscene: the grid, the path, the places and their links, for
           `SceneViewer3D map.3Dscene`; needs grid.gridmap.gz,
           topology.graphml and trajectory.txt
  all      the three
The files go into MAPDIR, or DIR (created if needed); each is written
atomically. Prints the path of each file written.
Exit code: 0 written; 1 bad input (missing folder or file, bad data) or a
file that cannot be written; 2 bad command line (unknown option or format,
no --format).)";
	return h;
}

/** dir/name, which must be a file: else "<path>: cannot open file (missing)". */
std::string requireFile(const std::string& dir, const char* name)
{
	const fs::path p = fs::path(dir) / name;
	std::error_code ec;
	if (!fs::is_regular_file(p, ec))
		throw std::runtime_error(p.string() + ": cannot open file (missing)");
	return p.string();
}

/** Appends the format `name` ("all": every format) to `formats`, unless
 * there already; a CLI::ValidationError for an unknown name. */
void addFormat(std::vector<ExportFormat>& formats, const std::string& name)
{
	std::vector<ExportFormat> picked;
	if (name == "all")
		picked = allExportFormats();
	else
	{
		try
		{
			picked.push_back(parseExportFormat(name));
		}
		catch (const std::invalid_argument&)
		{
			throw CLI::ValidationError(
				"--format: expected ros, tum, 3dscene or all, got '" + name + "'");
		}
	}
	for (const auto f : picked)
		if (std::find(formats.begin(), formats.end(), f) == formats.end()) formats.push_back(f);
}
}  // namespace

ExportApp::ExportApp(std::ostream& out) : AppBase("gbaram-export", exportHelp(), out) {}

void ExportApp::addOptions(CLI::App& cli)
{
	auto& a = args_;
	cli.add_option("MAPDIR", a.map_dir, "a map folder written by gbaram-slam")
		->required()
		->type_name("");
	cli.add_option_function<std::vector<std::string>>(
		   "--format",
		   [&a](const std::vector<std::string>& names) {
		for (const auto& n : names) addFormat(a.formats, n);
		   },
		   "ros, tum, 3dscene or all (below); more than once, or a list\n\"ros,tum\"")
		->required()
		->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
		->delimiter(',')
		->type_name("FORMAT");
	addTextOption(cli, "--out", a.out_dir, "DIR", "output folder (default: MAPDIR)");
}

bool ExportApp::wants(ExportFormat f) const
{
	return std::find(args_.formats.begin(), args_.formats.end(), f) != args_.formats.end();
}

void ExportApp::configure()
{
	const std::string& dir = args_.map_dir;
	map_ = HybridMap();
	if (wants(ExportFormat::Scene))
	{
		map_ = loadHybridMap(dir);
		return;
	}
	std::error_code ec;
	if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": no such map folder");
	if (wants(ExportFormat::Ros)) map_.grid = loadGridFile(requireFile(dir, "grid.gridmap.gz"));
	if (wants(ExportFormat::Tum))
		map_.trajectory = loadTrajectoryTxt(requireFile(dir, "trajectory.txt"));
}

std::string ExportApp::outputDir() const
{
	return args_.out_dir.empty() ? args_.map_dir : args_.out_dir;
}

int ExportApp::run()
{
	const std::string dir = outputDir();
	std::error_code ec;
	fs::create_directories(dir, ec);
	if (!fs::is_directory(dir, ec))
		throw std::runtime_error(dir + ": cannot create the output folder");
	written_ = writeExports(dir, map_, args_.formats);
	for (const auto& f : written_) out_ << f << "\n";
	return kExitOk;
}

}  // namespace gbaram_apps
