// gbaram-plan: shortest route between two places of a hybrid map (A*).
#include <gbaram_apps/plan/PlanApp.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
	try
	{
		gbaram_apps::PlanApp app;
		if (!app.initialize(argc, argv)) return 0;
		return app.run();
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "gbaram-plan: error: %s\n", e.what());
		return 1;
	}
}
