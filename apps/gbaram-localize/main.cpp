// gbaram-localize: localization and global re-localization on a saved map.
#include <gbaram_apps/localize/LocalizeApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::LocalizeApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
