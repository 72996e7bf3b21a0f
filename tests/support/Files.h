/* gbaram_test — a whole file as a string, and back. */
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace gbaram_test
{
/** The bytes of the file at `path` ("" if it cannot be opened). */
inline std::string readFile(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	std::ostringstream s;
	s << f.rdbuf();
	return s.str();
}

/** Writes `text` to `path` as it is (binary), replacing what was there. */
inline void writeFile(const std::string& path, const std::string& text)
{
	std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace gbaram_test
