// gbaram-view: watch a log being mapped scan by scan, or explore a saved map.
#include <gbaram_apps/view/ViewApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::ViewApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
