// gbaram-export: a map folder for other tools (ROS map_server, evo, SceneViewer3D).
#include <gbaram_apps/export/ExportApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::ExportApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
