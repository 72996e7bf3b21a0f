#include <gbaram_apps/io/PngCheck.h>

#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
uint32_t bigEndian32(const std::string& b, std::size_t at)
{
	auto u = [&](std::size_t i) { return static_cast<uint32_t>(static_cast<unsigned char>(b[i])); };
	return (u(at) << 24) | (u(at + 1) << 16) | (u(at + 2) << 8) | u(at + 3);
}
}  // namespace

std::string pngProblem(const std::string& b)
{
	static const std::string signature("\x89PNG\r\n\x1a\n", 8);
	if (b.empty()) return "empty file";
	if (b.compare(0, signature.size(), signature) != 0) return "no PNG signature";
	std::size_t at = signature.size();
	bool idat = false;
	for (std::size_t chunk = 0;; chunk++)
	{
		if (b.size() - at < 12) return "truncated (chunk " + std::to_string(chunk) + " cut)";
		const uint32_t len = bigEndian32(b, at);
		const std::string type = b.substr(at + 4, 4);
		if (len > b.size() - at - 12)
			return "truncated (chunk " + std::to_string(chunk) + " '" + type + "' cut)";
		const auto* p = reinterpret_cast<const Bytef*>(b.data() + at + 4);
		if (crc32(crc32(0L, Z_NULL, 0), p, len + 4) != bigEndian32(b, at + 8 + len))
			return "bad CRC in chunk " + std::to_string(chunk) + " '" + type + "'";
		if (chunk == 0 && type != "IHDR") return "first chunk is not IHDR";
		idat = idat || type == "IDAT";
		at += 12 + len;
		if (type == "IEND")
		{
			if (!idat) return "no image data (IDAT)";
			return at == b.size() ? "" : "data after IEND";
		}
	}
}

void requireCompletePng(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) throw std::runtime_error("cannot read it back");
	const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	if (in.bad()) throw std::runtime_error("cannot read it back");
	const std::string why = pngProblem(bytes);
	if (!why.empty()) throw std::runtime_error("incomplete PNG written (" + why + ")");
}

}  // namespace gbaram_apps
