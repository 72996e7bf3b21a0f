#include <gbaram_apps/run/StopSignals.h>

#include <atomic>
#include <csignal>

#include <signal.h>

namespace gbaram_apps
{
namespace
{
std::atomic<bool> g_stop{false};
extern "C" void onStopSignal(int)
{
	g_stop = true;
}
}  // namespace

void ignoreBrokenPipe()
{
	struct sigaction sa = {};
	sa.sa_handler = SIG_IGN;
	sigemptyset(&sa.sa_mask);
	::sigaction(SIGPIPE, &sa, nullptr);
}

StopSignals::StopSignals()
{
	g_stop = false;
	old_int_ = std::signal(SIGINT, onStopSignal);
	old_term_ = std::signal(SIGTERM, onStopSignal);
}

StopSignals::~StopSignals()
{
	std::signal(SIGINT, old_int_);
	std::signal(SIGTERM, old_term_);
}

bool StopSignals::requested()
{
	return g_stop;
}

}  // namespace gbaram_apps
