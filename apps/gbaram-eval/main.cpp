// gbaram-eval: scores a trajectory.txt against Kümmerle relations or a
// ground-truth path (timestamp x y phi).
#include <gbaram_apps/eval/EvalApp.h>

int main(int argc, char** argv)
{
	gbaram_apps::EvalApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
