/* gbaram_scip — a SCIP 2.0 laser on TCP: a server thread bound to
 * 127.0.0.1 only, one client at a time, that answers commands with
 * ScipResponder and, while MD/MS is active, sends one scan per period from
 * a list, at the device's real rate. Faults can be injected on request. */
#pragma once

#include <gbaram_scip/ScipResponder.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace gbaram_scip
{
enum class Fault
{
	Disconnect,	 //!< close the connection and stop listening for `seconds` (connections refused)
	Stall,	//!< send nothing (and answer nothing) for `seconds`
	Garbage,  //!< `count` random bytes (some LFs) inside the next scan, after its first data line
	ChecksumError,	//!< next `count` scans: one data line has a wrong checksum
	ShortScan,	//!< next `count` scans: the last data line is missing
	/** The next scan stops halfway and the connection is reset (RST, the
	 * client's next write fails with EPIPE); connections are then refused
	 * for `seconds` (0: at once accepted again). */
	Cut,
	/** Close the connection now; on the reconnections, each of the next
	 * `count` commands is answered and 5 ms later the connection is reset
	 * (RST): the client, which has read the answer, writes its next command
	 * to a closed socket. */
	Hangup
};
const char* faultName(Fault f);
/** "disconnect" | "stall" | "garbage" | "checksum" | "short" | "cut" |
 * "hangup"; throws std::invalid_argument on anything else. */
Fault parseFault(const std::string& name);

/** What the emulator does when its list ends (loop off). */
enum class AtEnd
{
	Idle,  //!< keep the connection, send nothing more
	/** Close the connection (FIN); later connections: each command is
	 * answered, then the connection closed 5 ms later (as Hangup). */
	Close,
	Reset  //!< the same with resets (RST): the client's next write fails
};
const char* atEndName(AtEnd a);
/** "idle" | "close" | "reset"; throws std::invalid_argument otherwise. */
AtEnd parseAtEnd(const std::string& name);

/** Makes close(fd) reset the connection (SO_LINGER 0: RST) instead of
 * closing it in order (FIN). */
void resetOnClose(int fd);

struct EmulatorOptions
{
	uint16_t port = 0;	//!< TCP port on 127.0.0.1 (0: any free port)
	double rate_hz = 0;	 //!< scans per second (0: from the device's SCAN rpm)
	bool loop = false;	//!< start the list again at its end (else: stop sending)
	/** While the link is down (disconnect, stall, cut) the scan list pauses (the
	 * robot's safety stop) — false: it keeps running and those scans are
	 * lost, as a robot that keeps driving. */
	bool pause_while_down = true;
	AtEnd at_end = AtEnd::Idle;	 //!< at the end of the list (loop off)
	uint32_t seed = 1;	//!< garbage bytes
	ScipDeviceInfo device;
};

struct EmulatorStats
{
	std::size_t connections = 0, scans_sent = 0, commands = 0;
	std::size_t faults_injected = 0;
	std::size_t resets = 0;	 //!< connections closed with a reset (Cut, Hangup, AtEnd::Reset)
	bool finished = false;	//!< the list was sent to its end (loop off)
	std::vector<std::string> command_log;  //!< every command line received
	/** Steady-clock time (seconds since the clock's epoch) at which each
	 * scan was written to the socket, in order: for lag measurements. */
	std::vector<double> sent_at_s;
	/** The list index of each scan sent, in order (a robot that kept moving
	 * while the link was down skips indices). */
	std::vector<std::size_t> sent_index;
};

class ScipEmulator
{
   public:
	/** `scans`: ranges per device step (ScipDeviceInfo::steps() each). */
	ScipEmulator(EmulatorOptions opts, std::vector<std::vector<uint32_t>> scans);
	~ScipEmulator();
	ScipEmulator(const ScipEmulator&) = delete;
	ScipEmulator& operator=(const ScipEmulator&) = delete;

	/** Binds 127.0.0.1:port and starts the server thread. Throws
	 * std::runtime_error naming the address on failure. */
	void start();
	void stop();
	uint16_t port() const { return port_; }

	/** Faults: `value` is seconds (Disconnect, Stall, Cut) or a count. */
	void inject(Fault f, double value);

	EmulatorStats stats() const;
	/** Index of the next scan of the list to send. */
	std::size_t nextIndex() const;

   private:
	using time_point = std::chrono::steady_clock::time_point;
	/** The link as a session sees it: Kicked (a Disconnect fault: close the
	 * connection), Stalled (send and answer nothing) or Up. */
	enum class Link
	{
		Up,
		Stalled,
		Kicked
	};

	void serve();
	/** One client, until it closes, a send fails, a Disconnect, Cut,
	 * Hangup, the end of the list (AtEnd) or stop(). Sets reset_ when the
	 * connection must be closed with a reset. */
	void session(int fd);
	Link linkState(time_point now);
	/** pause_while_down off: skips the scans of the list that went by while
	 * the link was down. */
	void skipDownScans(time_point now);
	/** Waits up to `timeoutMs` for input and answers every complete command
	 * line; false when the client closed or a reply could not be sent. */
	bool serveCommands(int fd, ScipResponder& r, std::string& in, int timeoutMs);
	/** The scan GD/GS return: the current one of the list, stamped now. */
	ScipScan currentScan();
	/** Sends the next scan of the list (MD/MS), stamped at `stampAt`; false
	 * when the send failed. */
	bool sendNextScan(int fd, ScipResponder& r, time_point stampAt);
	bool sendAll(int fd, const std::string& bytes);
	/** After an answer: Hangup, or the end of the list (AtEnd): waits 5 ms,
	 * sets reset_ (RST, else FIN) and returns true (close the session). */
	bool hangUpAfterAnswer();
	/** True once after a Cut was injected (then the link goes down for its
	 * seconds). */
	bool takeCut();
	std::string scanBytes(ScipResponder& r, const ScipScan& s);

	EmulatorOptions opts_;
	std::vector<std::vector<uint32_t>> scans_;
	int listen_fd_ = -1;
	uint16_t port_ = 0;
	std::thread thread_;
	std::atomic<bool> stop_{false};
	mutable std::mutex mtx_;
	EmulatorStats stats_;
	std::size_t next_ = 0;
	std::chrono::steady_clock::time_point t0_, down_until_, stall_until_, down_since_;
	std::size_t garbage_ = 0, bad_sum_ = 0, short_ = 0, hangup_ = 0;
	bool kick_ = false, cut_ = false;
	double cut_down_s_ = 0;
	bool reset_ = false;  //!< server thread only: close the session's socket with RST
	uint64_t rng_;
};

}  // namespace gbaram_scip
