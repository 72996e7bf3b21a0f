#include <gbaram_scip/ScipCodec.h>

#include <stdexcept>

namespace gbaram_scip
{
char checksum(std::string_view bytes)
{
	unsigned sum = 0;
	for (const char c : bytes) sum += static_cast<unsigned char>(c);
	return static_cast<char>((sum & 0x3Fu) + 0x30u);
}

std::string encode(uint32_t value, int chars)
{
	if (chars < 2 || chars > 4)
		throw std::invalid_argument(
			"SCIP encode: width must be 2, 3 or 4, got " + std::to_string(chars));
	if (value >= (1u << (6 * chars)))
		throw std::out_of_range(
			"SCIP encode: " + std::to_string(value) + " does not fit in " + std::to_string(chars) +
			" characters");
	std::string s(static_cast<std::size_t>(chars), '0');
	for (int i = chars - 1; i >= 0; i--)
	{
		s[static_cast<std::size_t>(i)] = static_cast<char>((value & 0x3Fu) + 0x30u);
		value >>= 6;
	}
	return s;
}

uint32_t decode(std::string_view chars)
{
	if (chars.empty() || chars.size() > 4)
		throw std::invalid_argument("SCIP decode: 1 to 4 characters expected");
	uint32_t v = 0;
	for (const char c : chars)
	{
		const int d = static_cast<unsigned char>(c) - 0x30;
		if (d < 0 || d > 0x3F)
			throw std::invalid_argument(
				std::string("SCIP decode: character '") + c + "' is outside 0x30..0x6F");
		v = (v << 6) | static_cast<uint32_t>(d);
	}
	return v;
}

std::string line(std::string_view payload)
{
	std::string s(payload);
	s += checksum(payload);
	s += '\n';
	return s;
}

std::string dataBlock(std::string_view encoded)
{
	std::string out;
	out.reserve(encoded.size() + encoded.size() / 32 + 4);
	for (std::size_t i = 0; i < encoded.size(); i += 64) out += line(encoded.substr(i, 64));
	return out;
}

}  // namespace gbaram_scip
