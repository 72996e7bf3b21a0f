/* gbaram_test — a scratch folder that lives as long as the test. */
#pragma once

#include "Files.h"
#include "TestData.h"

#include <filesystem>
#include <string>
#include <system_error>

namespace gbaram_test
{
/** A new, empty folder made by makeTempDir(tag), removed with its contents
 * when the object goes out of scope. */
class TempDir
{
   public:
	explicit TempDir(const std::string& tag) : dir(makeTempDir(tag)) {}
	~TempDir()
	{
		std::error_code ec;
		std::filesystem::remove_all(dir, ec);
	}
	TempDir(const TempDir&) = delete;
	TempDir& operator=(const TempDir&) = delete;

	/** dir / name, as a string (nothing is created). */
	std::string path(const std::string& name) const { return (dir / name).string(); }

	/** Writes `text` to dir / name and returns that path. */
	std::string write(const std::string& name, const std::string& text) const
	{
		const std::string p = path(name);
		writeFile(p, text);
		return p;
	}

	const std::filesystem::path dir;
};

}  // namespace gbaram_test
