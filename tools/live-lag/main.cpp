// gbaram-live-lag: end-to-end lag of gbaram-slam-live against the SCIP emulator.
#include "LiveLagApp.h"

int main(int argc, char** argv)
{
	gbaram_live_lag::LiveLagApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
