// gbaram-slam-live: live odometry-free SSGA laser SLAM from an MRPT 2D laser driver.
#include <gbaram_apps/live/LiveSlamApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::LiveSlamApp app;
	return gbaram_apps::runApp(app, argc, argv);  // _Exit if the driver got stuck
}
