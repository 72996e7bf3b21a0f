/* libFuzzer harness: a CARMEN log (CarmenLogReader: content sniffing, the
 * precount pass, the CLF line parsers), then the scans into the builder as
 * gbaram-slam does. Seeds: corpus/carmen (lines of the Radish logs). */
#include "FuzzSupport.h"

#include <gbaram_apps/io/CarmenLogReader.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	static gbaram_fuzz::MemFile file;
	file.assign(data, size);
	try
	{
		gbaram_apps::CarmenLogReader reader(file.path());
		gbaram_fuzz::feedScans(reader, 4);
	}
	catch (const std::exception&)
	{
		// A one-line error is the expected answer to a bad log.
	}
	return 0;
}
