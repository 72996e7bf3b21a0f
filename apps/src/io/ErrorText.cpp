/* gbaram_apps — an exception's text as one line. See ErrorText.h. */
#include <gbaram_apps/io/ErrorText.h>

#include <cctype>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gbaram_apps
{
namespace
{
constexpr std::string_view kBanner = "==== MRPT exception ====";
constexpr std::string_view kMessage = "Message:";

std::string trimmed(std::string_view s)
{
	std::string out;
	for (const char c : s) out += std::iscntrl(static_cast<unsigned char>(c)) ? ' ' : c;
	const auto b = out.find_first_not_of(' ');
	if (b == std::string::npos) return {};
	return out.substr(b, out.find_last_not_of(' ') - b + 1);
}

/** The first "Message:" of `text` that is not itself another MRPT text,
 * after the context of those that are ("outer: ==== MRPT exception ..."). */
std::string firstMessage(const std::string& text)
{
	std::istringstream lines(text);
	std::string context;
	for (std::string line; std::getline(lines, line);)
	{
		const std::string t = trimmed(line);
		if (t.rfind(kMessage, 0) != 0) continue;
		const std::string m = trimmed(std::string_view(t).substr(kMessage.size()));
		const auto banner = m.find(kBanner);
		if (banner == std::string::npos)
		{
			if (!m.empty()) return context + m;
			continue;
		}
		if (const auto c = trimmed(std::string_view(m).substr(0, banner)); !c.empty())
			context += c + " ";
	}
	return trimmed(context);
}
}  // namespace

std::string oneLineError(const std::string& what)
{
	const auto banner = what.find(kBanner);
	if (banner == std::string::npos)
	{
		std::istringstream lines(what);
		for (std::string line; std::getline(lines, line);)
			if (std::string t = trimmed(line); !t.empty()) return t;
		return "unknown error";
	}
	// Text before the banner (a file name, a context): kept, on one line.
	const std::string prefix = trimmed(std::string_view(what).substr(0, banner));
	std::string msg = firstMessage(what.substr(banner));
	if (msg.empty()) msg = "internal error (MRPT exception without a message)";
	if (prefix.empty()) return msg;
	// "file: " + message, or "context " + message.
	return prefix + (prefix.back() == ':' ? " " : ": ") + msg;
}

std::string oneLineError(const std::exception& e)
{
	return oneLineError(std::string(e.what()));
}

void failAtLine(const std::string& path, std::size_t line, const std::string& what)
{
	throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

}  // namespace gbaram_apps
