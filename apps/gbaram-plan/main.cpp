// gbaram-plan: shortest route between two places of a hybrid map (A*).
#include <gbaram_apps/plan/PlanApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::PlanApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
