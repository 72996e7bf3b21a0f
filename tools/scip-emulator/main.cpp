// scip-emulator: a SCIP 2.0 (Hokuyo) laser on 127.0.0.1 for testing.
#include <gbaram_scip/EmulatorApp.h>

int main(int argc, char** argv)
{
	gbaram_scip::EmulatorApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
