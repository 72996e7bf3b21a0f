#include <gbaram_scip/ScipEmulator.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace gbaram_scip
{
using clock_type = std::chrono::steady_clock;

ScipEmulator::ScipEmulator(EmulatorOptions opts, std::vector<std::vector<uint32_t>> scans)
	: opts_(std::move(opts)),
	  scans_(std::move(scans)),
	  rng_(opts_.seed * 6364136223846793005ULL + 1)
{
	opts_.device.validate();
	if (opts_.rate_hz <= 0) opts_.rate_hz = opts_.device.scan_rpm / 60.0;
	for (std::size_t i = 0; i < scans_.size(); i++)
		if (scans_[i].size() != opts_.device.steps())
			throw std::invalid_argument(
				"ScipEmulator: scan " + std::to_string(i) + " has " +
				std::to_string(scans_[i].size()) + " ranges, the device has " +
				std::to_string(opts_.device.steps()) + " steps");
}

ScipEmulator::~ScipEmulator()
{
	stop();
}

namespace
{
/** A listening socket on 127.0.0.1:port (never another address); -1 and
 * `err` set on failure. */
int listenLoopback(uint16_t port, std::string& err)
{
	const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
	if (fd < 0)
	{
		err = std::strerror(errno);
		return -1;
	}
	const int one = 1;
	::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
	sockaddr_in a{};
	a.sin_family = AF_INET;
	a.sin_port = htons(port);
	a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);	 // 127.0.0.1 only
	if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0)
	{
		err = std::strerror(errno);
		::close(fd);
		return -1;
	}
	return fd;
}
}  // namespace

void ScipEmulator::start()
{
	std::string err;
	listen_fd_ = listenLoopback(opts_.port, err);
	if (listen_fd_ < 0)
		throw std::runtime_error(
			"scip-emulator: cannot listen on 127.0.0.1:" + std::to_string(opts_.port) + ": " + err);
	sockaddr_in a{};
	socklen_t len = sizeof a;
	::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
	port_ = ntohs(a.sin_port);
	t0_ = clock_type::now();
	stop_ = false;
	thread_ = std::thread([this] { serve(); });
}

void ScipEmulator::stop()
{
	stop_ = true;
	if (thread_.joinable()) thread_.join();
	if (listen_fd_ >= 0) ::close(listen_fd_);
	listen_fd_ = -1;
}

EmulatorStats ScipEmulator::stats() const
{
	std::lock_guard<std::mutex> lk(mtx_);
	return stats_;
}

std::size_t ScipEmulator::nextIndex() const
{
	std::lock_guard<std::mutex> lk(mtx_);
	return next_;
}

void ScipEmulator::serve()
{
	while (!stop_)
	{
		bool down;
		{
			std::lock_guard<std::mutex> lk(mtx_);
			down = clock_type::now() < down_until_;
			kick_ = false;
		}
		if (down)
		{
			// Link down: nobody listens, connections are refused.
			if (listen_fd_ >= 0) ::close(listen_fd_);
			listen_fd_ = -1;
			std::this_thread::sleep_for(std::chrono::milliseconds(10));
			continue;
		}
		if (listen_fd_ < 0)
		{
			std::string err;
			listen_fd_ = listenLoopback(port_, err);
			if (listen_fd_ < 0)
			{
				std::this_thread::sleep_for(std::chrono::milliseconds(50));
				continue;
			}
		}
		pollfd p{listen_fd_, POLLIN, 0};
		if (::poll(&p, 1, 50) <= 0) continue;
		const int fd = ::accept(listen_fd_, nullptr, nullptr);
		if (fd < 0) continue;
		{
			std::lock_guard<std::mutex> lk(mtx_);
			stats_.connections++;
		}
		reset_ = false;
		session(fd);
		if (reset_)
		{
			resetOnClose(fd);
			std::lock_guard<std::mutex> lk(mtx_);
			stats_.resets++;
		}
		{
			// A disconnect: stop listening before the client sees the close.
			std::lock_guard<std::mutex> lk(mtx_);
			if (clock_type::now() < down_until_ && listen_fd_ >= 0)
			{
				::close(listen_fd_);
				listen_fd_ = -1;
			}
		}
		::close(fd);
	}
}

bool ScipEmulator::sendAll(int fd, const std::string& bytes)
{
	std::size_t off = 0;
	while (off < bytes.size())
	{
		const ssize_t n = ::send(fd, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
		if (n <= 0)
		{
			if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
			return false;
		}
		off += static_cast<std::size_t>(n);
	}
	return true;
}

bool ScipEmulator::hangUpAfterAnswer()
{
	{
		std::lock_guard<std::mutex> lk(mtx_);
		const bool atEnd = stats_.finished && opts_.at_end != AtEnd::Idle;
		if (hangup_ == 0 && !atEnd) return false;
		reset_ = hangup_ > 0 || opts_.at_end == AtEnd::Reset;
		if (hangup_ > 0) hangup_--;
	}
	// The client has read the answer by now and prepares its next command.
	std::this_thread::sleep_for(std::chrono::milliseconds(5));
	return true;
}

bool ScipEmulator::takeCut()
{
	std::lock_guard<std::mutex> lk(mtx_);
	if (!cut_) return false;
	cut_ = false;
	// The robot goes on (pause_while_down off): the scans of the outage are lost.
	down_since_ = clock_type::now();
	down_until_ = down_since_ +
		std::chrono::duration_cast<clock_type::duration>(
					  std::chrono::duration<double>(cut_down_s_));
	return true;
}

ScipScan ScipEmulator::currentScan()
{
	ScipScan s;
	std::lock_guard<std::mutex> lk(mtx_);
	if (!scans_.empty()) s.ranges_mm = scans_[std::min(next_, scans_.size() - 1)];
	s.timestamp_ms = static_cast<uint32_t>(
		std::chrono::duration_cast<std::chrono::milliseconds>(clock_type::now() - t0_).count());
	return s;
}

ScipEmulator::Link ScipEmulator::linkState(clock_type::time_point now)
{
	std::lock_guard<std::mutex> lk(mtx_);
	if (kick_)
	{
		kick_ = false;
		down_since_ = now;
		return Link::Kicked;
	}
	if (!(now < stall_until_)) return Link::Up;
	if (down_since_ == clock_type::time_point{}) down_since_ = now;
	return Link::Stalled;
}

void ScipEmulator::skipDownScans(clock_type::time_point now)
{
	if (opts_.pause_while_down || down_since_ == clock_type::time_point{}) return;
	const double s = std::chrono::duration<double>(now - down_since_).count();
	std::lock_guard<std::mutex> lk(mtx_);
	next_ += static_cast<std::size_t>(s * opts_.rate_hz);
	down_since_ = {};
}

bool ScipEmulator::serveCommands(int fd, ScipResponder& r, std::string& in, int timeoutMs)
{
	pollfd p{fd, POLLIN, 0};
	if (::poll(&p, 1, timeoutMs) <= 0) return true;
	char buf[512];
	const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
	if (n <= 0) return false;  // client closed
	in.append(buf, static_cast<std::size_t>(n));
	std::size_t lf;
	while ((lf = in.find('\n')) != std::string::npos)
	{
		std::string cmd = in.substr(0, lf);
		in.erase(0, lf + 1);
		if (!cmd.empty() && cmd.back() == '\r') cmd.pop_back();
		if (cmd.empty()) continue;
		{
			std::lock_guard<std::mutex> lk(mtx_);
			stats_.commands++;
			if (stats_.command_log.size() < 10000) stats_.command_log.push_back(cmd);
		}
		if (!sendAll(fd, r.handle(cmd, currentScan()))) return false;
		if (hangUpAfterAnswer()) return false;
	}
	return true;
}

bool ScipEmulator::sendNextScan(int fd, ScipResponder& r, clock_type::time_point stampAt)
{
	std::size_t idx;
	{
		std::lock_guard<std::mutex> lk(mtx_);
		if (next_ >= scans_.size())
		{
			if (opts_.loop && !scans_.empty())
				next_ = 0;
			else
			{
				stats_.finished = true;
				reset_ = opts_.at_end == AtEnd::Reset;
				return opts_.at_end == AtEnd::Idle;
			}
		}
		idx = next_;
	}
	ScipScan s;
	s.ranges_mm = scans_[idx];
	s.timestamp_ms = static_cast<uint32_t>(
		std::chrono::duration_cast<std::chrono::milliseconds>(stampAt - t0_).count());
	const std::string msg = scanBytes(r, s);
	if (msg.empty()) return true;
	if (takeCut())
	{
		sendAll(fd, msg.substr(0, msg.size() / 2));	 // Cut: half a scan, then RST
		reset_ = true;
		return false;
	}
	if (!sendAll(fd, msg)) return false;
	const double sentAt =
		std::chrono::duration<double>(clock_type::now().time_since_epoch()).count();
	std::lock_guard<std::mutex> lk(mtx_);
	next_++;
	stats_.scans_sent++;
	stats_.sent_at_s.push_back(sentAt);
	stats_.sent_index.push_back(idx);
	return true;
}

void ScipEmulator::session(int fd)
{
	ScipResponder r(opts_.device);
	const auto period = std::chrono::duration_cast<clock_type::duration>(
		std::chrono::duration<double>(1.0 / opts_.rate_hz));
	auto nextDue = clock_type::now();
	bool wasStreaming = false;
	std::string in;
	while (!stop_)
	{
		auto now = clock_type::now();
		const Link link = linkState(now);
		if (link == Link::Kicked) return;  // closes the connection
		if (link == Link::Stalled)
		{
			std::this_thread::sleep_for(std::chrono::milliseconds(5));
			nextDue = clock_type::now();
			continue;
		}
		skipDownScans(now);
		int timeoutMs = 20;
		if (r.streaming())
			timeoutMs = static_cast<int>(std::clamp<long>(
				std::chrono::duration_cast<std::chrono::milliseconds>(nextDue - now).count(), 0,
				20));
		if (!serveCommands(fd, r, in, timeoutMs)) return;
		now = clock_type::now();
		if (!r.streaming())
		{
			wasStreaming = false;
			continue;
		}
		if (!wasStreaming)
		{
			wasStreaming = true;
			nextDue = now + period;
			continue;
		}
		if (now < nextDue) continue;
		// The device clock stamps the scan at its nominal time, as a real
		// laser does (regular periods), not at the moment it is written.
		const auto stampAt = nextDue;
		nextDue += period;
		if (nextDue < now) nextDue = now + period;	// fell behind (e.g. paused): no burst
		if (!sendNextScan(fd, r, stampAt)) return;
	}
}

}  // namespace gbaram_scip
