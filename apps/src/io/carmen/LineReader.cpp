/* gbaram_apps — lines of a plain or gz file. See LineReader.h. */
#include "LineReader.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps::carmen
{
namespace
{
constexpr std::size_t kChunk = 256 * 1024;

void append(std::string& line, const char* b, const char* e, bool& overlong)
{
	const std::size_t room = kMaxLine - std::min(kMaxLine, line.size());
	const auto n = std::size_t(e - b);
	if (n > room) overlong = true;
	line.append(b, std::min(n, room));
}
}  // namespace

LineReader::LineReader(const std::string& path)
{
	if (!std::filesystem::is_regular_file(path) || !in_.open(path))
		throw std::runtime_error("cannot open '" + path + "': no such file");
}

bool LineReader::getLine(std::string& line, bool& overlong)
{
	line.clear();
	overlong = false;
	bool any = false;
	for (;;)
	{
		if (pos_ == buf_.size() && !refill()) break;
		any = true;
		const char* b = buf_.data() + pos_;
		const char* e = buf_.data() + buf_.size();
		const auto* nl = static_cast<const char*>(std::memchr(b, '\n', std::size_t(e - b)));
		const char* stop = nl ? nl : e;
		append(line, b, stop, overlong);
		pos_ = std::size_t(stop - buf_.data()) + (nl ? 1 : 0);
		if (nl) break;
	}
	if (!line.empty() && line.back() == '\r') line.pop_back();
	return any;
}

bool LineReader::onlyWhitespaceLeft()
{
	for (;;)
	{
		if (pos_ == buf_.size() && !refill()) return true;
		for (; pos_ < buf_.size(); ++pos_)
			if (!std::isspace(static_cast<unsigned char>(buf_[pos_]))) return false;
	}
}

bool LineReader::refill()
{
	if (eof_) return false;
	buf_.resize(kChunk);
	std::size_t n = 0;
	try
	{
		n = in_.Read(buf_.data(), kChunk);
	}
	catch (const std::exception&)
	{
		readFailed_ = true;
	}
	buf_.resize(n);
	pos_ = 0;
	if (n == 0) eof_ = true;
	return n != 0;
}

}  // namespace gbaram_apps::carmen
