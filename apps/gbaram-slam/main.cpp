// gbaram-slam: odometry-free SSGA laser SLAM on a rawlog or CARMEN log.
#include <gbaram_apps/run/SlamApp.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
	try
	{
		gbaram_apps::SlamApp app;
		if (!app.initialize(argc, argv)) return 0;
		return app.run();
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "gbaram-slam: error: %s\n", e.what());
		return 1;
	}
}
