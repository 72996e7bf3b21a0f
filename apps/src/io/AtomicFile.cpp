#include <gbaram_apps/io/AtomicFile.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace gbaram_apps
{
namespace fs = std::filesystem;

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write)
{
	const fs::path target(path);
	fs::path tmp = target.parent_path() /
		(".tmp." + std::to_string(::getpid()) + "." + target.filename().string());
	// keep the extension (".png", ".gz") at the end of the temporary name
	try
	{
		write(tmp.string());
		if (!fs::exists(tmp)) throw std::runtime_error("nothing was written");
		fs::rename(tmp, target);
	}
	catch (const std::exception& e)
	{
		std::error_code ec;
		fs::remove(tmp, ec);
		throw std::runtime_error("cannot write '" + path + "': " + e.what());
	}
}

void writeTextAtomically(const std::string& path, const std::string& text)
{
	writeAtomically(path, [&](const std::string& tmp) {
		std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
		if (!f) throw std::runtime_error("cannot create '" + tmp + "'");
		f << text;
		f.flush();
		if (!f) throw std::runtime_error("write error on '" + tmp + "'");
	});
}

void writeGzAtomically(const std::string& path, const mrpt::serialization::CSerializable& obj)
{
	writeAtomically(path, [&](const std::string& tmp) {
		mrpt::io::CFileGZOutputStream f;
		if (!f.open(tmp)) throw std::runtime_error("cannot create '" + tmp + "'");
		mrpt::serialization::archiveFrom(f) << obj;
		f.close();
	});
}

}  // namespace gbaram_apps
