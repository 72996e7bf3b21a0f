// gbaram-live-lag: end-to-end lag of gbaram-slam-live against the SCIP emulator.
#include "LiveLagApp.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
	try
	{
		gbaram_live_lag::LiveLagApp app;
		if (!app.initialize(argc, argv)) return 0;
		return app.run();
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "gbaram-live-lag: error: %s\n", e.what());
		return 1;
	}
}
