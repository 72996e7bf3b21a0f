// gbaram-slam-live: live odometry-free SSGA laser SLAM from an MRPT 2D laser driver.
#include <gbaram_apps/live/LiveSlamApp.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv)
{
	try
	{
		gbaram_apps::LiveSlamApp app;
		if (!app.initialize(argc, argv)) return 0;
		const int rc = app.run();
		std::fflush(nullptr);
		if (!app.sensorStoppedCleanly()) std::_Exit(rc);  // a driver thread is still blocked
		return rc;
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "gbaram-slam-live: error: %s\n", e.what());
		return 1;
	}
}
