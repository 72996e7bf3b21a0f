// gbaram-slam: odometry-free SSGA laser SLAM on a rawlog or CARMEN log.
#include <gbaram_apps/run/SlamApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::SlamApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
