/* gbaram_scip — the faults of ScipEmulator: their names, injection, and
 * the corruptions of a scan on the wire (ScipEmulator.h). */
#include <gbaram_scip/ScipEmulator.h>

#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gbaram_scip
{
using clock_type = std::chrono::steady_clock;

const char* faultName(Fault f)
{
	switch (f)
	{
		case Fault::Disconnect: return "disconnect";
		case Fault::Stall: return "stall";
		case Fault::Garbage: return "garbage";
		case Fault::ChecksumError: return "checksum";
		case Fault::ShortScan: return "short";
		case Fault::Cut: return "cut";
		case Fault::Hangup: return "hangup";
	}
	return "?";
}

Fault parseFault(const std::string& name)
{
	for (Fault f :
		 {Fault::Disconnect, Fault::Stall, Fault::Garbage, Fault::ChecksumError, Fault::ShortScan,
		  Fault::Cut, Fault::Hangup})
		if (name == faultName(f)) return f;
	throw std::invalid_argument(
		"unknown fault '" + name + "' (disconnect, stall, garbage, checksum, short, cut, hangup)");
}

const char* atEndName(AtEnd a)
{
	switch (a)
	{
		case AtEnd::Idle: return "idle";
		case AtEnd::Close: return "close";
		case AtEnd::Reset: return "reset";
	}
	return "?";
}

AtEnd parseAtEnd(const std::string& name)
{
	for (AtEnd a : {AtEnd::Idle, AtEnd::Close, AtEnd::Reset})
		if (name == atEndName(a)) return a;
	throw std::invalid_argument("expected idle, close or reset, got '" + name + "'");
}

void resetOnClose(int fd)
{
	// SO_LINGER on, 0 s: close() sends RST and drops unsent data, so the
	// peer's next read fails with ECONNRESET and its next write with EPIPE.
	const linger l{1, 0};
	::setsockopt(fd, SOL_SOCKET, SO_LINGER, &l, sizeof l);
}

void ScipEmulator::inject(Fault f, double value)
{
	std::lock_guard<std::mutex> lk(mtx_);
	stats_.faults_injected++;
	const auto until = clock_type::now() +
		std::chrono::duration_cast<clock_type::duration>(
						   std::chrono::duration<double>(std::max(0.0, value)));
	const std::size_t n = static_cast<std::size_t>(std::max(0.0, std::round(value)));
	switch (f)
	{
		case Fault::Disconnect:
			kick_ = true;
			down_until_ = until;
			break;
		case Fault::Stall: stall_until_ = until; break;
		case Fault::Garbage: garbage_ += n; break;
		case Fault::ChecksumError: bad_sum_ += n; break;
		case Fault::ShortScan: short_ += n; break;
		case Fault::Cut:
			cut_ = true;
			cut_down_s_ = std::max(0.0, value);
			break;
		case Fault::Hangup:
			kick_ = true;
			hangup_ += n;
			break;
	}
}

std::string ScipEmulator::scanBytes(ScipResponder& r, const ScipScan& s)
{
	std::string msg = r.nextScanMessage(s);
	if (msg.empty()) return msg;
	std::lock_guard<std::mutex> lk(mtx_);
	// Line starts: echo, status, timestamp, data...
	auto nthLf = [&](int n) {
		std::size_t pos = std::string::npos;
		for (int i = 0; i < n; i++) pos = msg.find('\n', pos + 1);
		return pos;
	};
	if (bad_sum_ > 0)
	{
		bad_sum_--;
		// Corrupt the first data byte of the first data line (a bit error on
		// the wire): the line's checksum no longer matches.
		const std::size_t p = nthLf(3) + 1;
		if (p < msg.size()) msg[p] = static_cast<char>((((msg[p] - 0x30) + 1) & 0x3F) + 0x30);
	}
	if (short_ > 0)
	{
		short_--;
		// Drop the last data line (the one before the final empty line).
		const std::size_t endData = msg.size() - 1;	 // the final LF
		const std::size_t prev = msg.rfind('\n', endData - 1);
		const std::size_t lineStart = msg.rfind('\n', prev - 1) + 1;
		if (lineStart > nthLf(3)) msg.erase(lineStart, endData - lineStart);
	}
	if (garbage_ > 0)
	{
		std::string g;
		for (; garbage_ > 0; garbage_--)
		{
			rng_ = rng_ * 6364136223846793005ULL + 1442695040888963407ULL;
			const unsigned v = static_cast<unsigned>(rng_ >> 33) % 97u;
			g += v < 5 ? '\n' : static_cast<char>(0x21 + v % 94);
		}
		// Line noise inside the scan: after the first data line.
		const std::size_t p = nthLf(4) + 1;
		msg.insert(std::min(p, msg.size() - 1), g);
	}
	return msg;
}

}  // namespace gbaram_scip
