// scip-emulator: a SCIP 2.0 (Hokuyo) laser on 127.0.0.1 for testing.
#include <gbaram_scip/EmulatorApp.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
	try
	{
		gbaram_scip::EmulatorApp app;
		if (!app.initialize(argc, argv)) return 0;
		return app.run();
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "scip-emulator: error: %s\n", e.what());
		return 1;
	}
}
