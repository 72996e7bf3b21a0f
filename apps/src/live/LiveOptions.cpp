#include <gbaram_apps/live/LiveOptions.h>
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt_gbaram/OptionRead.h>

#include <ostream>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
double nonNeg(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& k, double def,
	bool strictlyPositive = false)
{
	const double v = mrpt_gbaram::options::readNumber(c, s, k, def);
	if (!(v >= 0) || (strictlyPositive && v <= 0))
		throw std::invalid_argument(
			"[" + s + "] " + k + ": must be " + (strictlyPositive ? "> 0" : ">= 0") + ", got " +
			c.read_string(s, k, ""));
	return v;
}
}  // namespace

void TLiveOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	save_period_s = nonNeg(c, s, "save_period_s", save_period_s);
	try
	{
		backlog_policy = parseBacklogPolicy(
			c.read_string(s, "backlog_policy", backlogPolicyName(backlog_policy)));
	}
	catch (const std::invalid_argument& e)
	{
		throw std::invalid_argument("[" + s + "] backlog_policy: " + e.what());
	}
	queue_max = mrpt_gbaram::options::readWhole(c, s, "queue_max", queue_max);
	if (queue_max < 1) throw std::invalid_argument("[" + s + "] queue_max: must be >= 1");
	no_scan_timeout_s = nonNeg(c, s, "no_scan_timeout_s", no_scan_timeout_s, true);
	reconnect_backoff_min_s = nonNeg(
		c, s, "reconnect_backoff_min_s", reconnect_backoff_min_s, true);
	reconnect_backoff_max_s = nonNeg(
		c, s, "reconnect_backoff_max_s", reconnect_backoff_max_s, true);
	if (reconnect_backoff_max_s < reconnect_backoff_min_s)
		throw std::invalid_argument(
			"[" + s + "] reconnect_backoff_max_s: must be >= reconnect_backoff_min_s");
	status_period_s = nonNeg(c, s, "status_period_s", status_period_s);
	rawlog_sync_period_s = nonNeg(c, s, "rawlog_sync_period_s", rawlog_sync_period_s);
	stop_timeout_s = nonNeg(c, s, "stop_timeout_s", stop_timeout_s);
	view_period_s = nonNeg(c, s, "view_period_s", view_period_s, true);
}

void TLiveOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	c.write(s, "save_period_s", save_period_s);
	c.write(s, "backlog_policy", std::string(backlogPolicyName(backlog_policy)));
	c.write(s, "queue_max", static_cast<uint64_t>(queue_max));
	c.write(s, "no_scan_timeout_s", no_scan_timeout_s);
	c.write(s, "reconnect_backoff_min_s", reconnect_backoff_min_s);
	c.write(s, "reconnect_backoff_max_s", reconnect_backoff_max_s);
	c.write(s, "status_period_s", status_period_s);
	c.write(s, "rawlog_sync_period_s", rawlog_sync_period_s);
	c.write(s, "stop_timeout_s", stop_timeout_s);
	c.write(s, "view_period_s", view_period_s);
}

void TLiveOptions::dumpToTextStream(std::ostream& o) const
{
	o << "------ [TLiveOptions] ------\n"
	  << "save_period_s            = " << save_period_s << " s\n"
	  << "backlog_policy           = " << backlogPolicyName(backlog_policy) << "\n"
	  << "queue_max                = " << queue_max << " scans\n"
	  << "no_scan_timeout_s        = " << no_scan_timeout_s << " s\n"
	  << "reconnect_backoff        = " << reconnect_backoff_min_s << " .. "
	  << reconnect_backoff_max_s << " s\n"
	  << "status_period_s          = " << status_period_s << " s\n"
	  << "rawlog_sync_period_s     = " << rawlog_sync_period_s << " s\n"
	  << "stop_timeout_s           = " << stop_timeout_s << " s\n";
}

}  // namespace gbaram_apps
