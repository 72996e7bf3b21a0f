#include <gbaram_scip/ScipCodec.h>
#include <gbaram_scip/ScipResponder.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace gbaram_scip
{
namespace
{
bool allDigits(const std::string& s, std::size_t from, std::size_t n)
{
	if (s.size() < from + n) return false;
	return std::all_of(
		s.begin() + static_cast<long>(from), s.begin() + static_cast<long>(from + n),
		[](unsigned char c) { return std::isdigit(c) != 0; });
}

uint32_t num(const std::string& s, std::size_t from, std::size_t n)
{
	return static_cast<uint32_t>(std::stoul(s.substr(from, n)));
}

/** echo LF status-line [body] LF */
std::string reply(const std::string& echo, const std::string& status, const std::string& body = {})
{
	return echo + "\n" + statusLine(status) + body + "\n";
}

/** `LABEL:value;sum LF` — the checksum covers LABEL:value (not the ';'),
 * as the SCIP 2.0 specification states for VV / PP / II lines. */
std::string infoLine(const std::string& label, const std::string& value)
{
	const std::string payload = label + ":" + value;
	return payload + ";" + checksum(payload) + "\n";
}
}  // namespace

std::string statusLine(const std::string& status)
{
	return line(status);
}

ScipResponder::ScipResponder(ScipDeviceInfo dev) : dev_(std::move(dev))
{
	dev_.validate();
}

std::string ScipResponder::encodeRanges(
	const ScipScan& scan, uint32_t start, uint32_t end, uint32_t cluster, int chars) const
{
	std::string enc;
	const uint32_t maxValue = (1u << (6 * chars)) - 1;
	for (uint32_t s = start; s <= end; s += cluster)
	{
		uint32_t v = maxValue;
		for (uint32_t k = s; k < s + cluster && k <= end; k++)
		{
			const std::size_t idx = k - dev_.amin;
			const uint32_t r = idx < scan.ranges_mm.size() ? scan.ranges_mm[idx] : 0;
			v = std::min(v, r);
		}
		enc += encode(std::min(v, maxValue), chars);
	}
	return dataBlock(enc);
}

std::string ScipResponder::handle(const std::string& command, const ScipScan& now)
{
	std::string cmd = command;
	if (!cmd.empty() && cmd.back() == '\r') cmd.pop_back();
	const std::string op = cmd.substr(0, 2);

	if (auto r = modeCommand(cmd)) return *r;
	if (op == "HS" || op == "CR" || op == "SS") return settingCommand(cmd);
	if (op == "TM") return timeCommand(cmd, now);
	if (cmd == "VV" || cmd == "PP" || cmd == "II") return infoCommand(cmd, now);
	if (op == "MD" || op == "MS" || op == "GD" || op == "GS") return measurement(cmd, now);
	return reply(cmd, "0E");
}

std::optional<std::string> ScipResponder::modeCommand(const std::string& cmd)
{
	if (cmd == "SCIP2.0") return reply(cmd, "00");
	if (cmd == "QT")
	{
		laser_on_ = false;
		stream_.reset();
		return reply(cmd, "00");
	}
	if (cmd == "BM")
	{
		if (time_mode_) return reply(cmd, "01");
		const bool was = laser_on_;
		laser_on_ = true;
		return reply(cmd, was ? "02" : "00");
	}
	if (cmd == "RS" || cmd == "RT")
	{
		laser_on_ = false;
		time_mode_ = false;
		stream_.reset();
		return reply(cmd, "00");
	}
	return std::nullopt;
}

std::string ScipResponder::settingCommand(const std::string& cmd)
{
	const std::string op = cmd.substr(0, 2);
	if (op == "HS")
		return (cmd.size() == 3 && (cmd[2] == '0' || cmd[2] == '1')) ? reply(cmd, "00")
																	 : reply(cmd, "01");
	if (op == "CR")
		return allDigits(cmd, 2, 2) && cmd.size() == 4 ? reply(cmd, "00") : reply(cmd, "01");
	return allDigits(cmd, 2, 6) && cmd.size() == 8 ? reply(cmd, "00") : reply(cmd, "01");  // SS
}

std::string ScipResponder::timeCommand(const std::string& cmd, const ScipScan& now)
{
	if (cmd == "TM0")
	{
		const bool was = time_mode_;
		time_mode_ = true;
		return reply(cmd, was ? "02" : "00");
	}
	if (cmd == "TM1")
		return time_mode_ ? reply(cmd, "00", line(encode(now.timestamp_ms & 0xFFFFFFu, 4)))
						  : reply(cmd, "01");
	if (cmd == "TM2")
	{
		const bool was = time_mode_;
		time_mode_ = false;
		return reply(cmd, was ? "00" : "03");
	}
	return reply(cmd, "0E");
}

std::string ScipResponder::infoCommand(const std::string& cmd, const ScipScan& now) const
{
	if (cmd == "VV")
		return reply(
			cmd, "00",
			infoLine("VEND", dev_.vendor) + infoLine("PROD", dev_.product) +
				infoLine("FIRM", dev_.firmware) + infoLine("PROT", "SCIP 2.0") +
				infoLine("SERI", dev_.serial));
	if (cmd == "PP")
		return reply(
			cmd, "00",
			infoLine("MODL", dev_.model) + infoLine("DMIN", std::to_string(dev_.dmin_mm)) +
				infoLine("DMAX", std::to_string(dev_.dmax_mm)) +
				infoLine("ARES", std::to_string(dev_.ares)) +
				infoLine("AMIN", std::to_string(dev_.amin)) +
				infoLine("AMAX", std::to_string(dev_.amax)) +
				infoLine("AFRT", std::to_string(dev_.afrt)) +
				infoLine("SCAN", std::to_string(dev_.scan_rpm)));
	char t[16];	 // II
	std::snprintf(t, sizeof t, "%06X", now.timestamp_ms & 0xFFFFFFu);
	return reply(
		cmd, "00",
		infoLine("MODL", dev_.model) + infoLine("LASR", laser_on_ ? "ON" : "OFF") +
			infoLine("SCSP", "Initial(" + std::to_string(dev_.scan_rpm) + "[rpm])") +
			infoLine("MESM", stream_ ? "Measuring by Sensitive Mode" : "Idle") +
			infoLine("SBPS", "Ethernet 100 [Mbps]") + infoLine("TIME", t) +
			infoLine("STAT", "Stable 000 no error."));
}

std::string ScipResponder::measurement(const std::string& cmd, const ScipScan& now)
{
	const bool continuous = cmd[0] == 'M';
	const std::size_t len = continuous ? 15 : 12;
	if (cmd.size() != len || !allDigits(cmd, 2, len - 2)) return reply(cmd, "0A");
	if (time_mode_) return reply(cmd, "0F");
	const uint32_t start = num(cmd, 2, 4), end = num(cmd, 6, 4);
	uint32_t cluster = num(cmd, 10, 2);
	if (cluster == 0) cluster = 1;
	if (start < dev_.amin || start > dev_.amax) return reply(cmd, "0B");
	if (end < start || end > dev_.amax) return reply(cmd, "0C");
	const int chars = cmd[1] == 'S' ? 2 : 3;
	if (!continuous)
	{
		if (!laser_on_) return reply(cmd, "10");
		return reply(
			cmd, "00",
			line(encode(now.timestamp_ms & 0xFFFFFFu, 4)) +
				encodeRanges(now, start, end, cluster, chars));
	}
	Stream s;
	s.head = cmd.substr(0, 13);
	s.start = start;
	s.end = end;
	s.cluster = cluster;
	s.chars = chars;
	s.skip = num(cmd, 12, 1);
	s.remaining = num(cmd, 13, 2);
	s.skipped = s.skip;	 // the first scan is sent, then `skip` are skipped
	stream_ = s;
	laser_on_ = true;
	return reply(cmd, "00");
}

std::string ScipResponder::nextScanMessage(const ScipScan& scan)
{
	if (!stream_) return {};
	Stream& s = *stream_;
	if (s.skipped < s.skip)
	{
		s.skipped++;
		return {};
	}
	s.skipped = 0;
	uint32_t left = 0;
	if (s.remaining > 0) left = s.remaining - 1;
	char cnt[3];
	std::snprintf(cnt, sizeof cnt, "%02u", left % 100);
	const std::string echo = s.head + cnt;
	std::string msg = echo + "\n" + statusLine("99") +
		line(encode(scan.timestamp_ms & 0xFFFFFFu, 4)) +
		encodeRanges(scan, s.start, s.end, s.cluster, s.chars) + "\n";
	if (s.remaining > 0 && --s.remaining == 0) stream_.reset();
	return msg;
}

}  // namespace gbaram_scip
