/* libFuzzer harness: an MRPT rawlog (RawlogScanSource: plain or gz, either
 * format), then the scans into the builder as gbaram-slam does. Seeds:
 * corpus/rawlog (short rawlogs written with MRPT's serialization). */
#include "FuzzSupport.h"

#include <gbaram_apps/io/RawlogScanSource.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	static gbaram_fuzz::MemFile file;
	file.assign(data, size);
	try
	{
		gbaram_apps::RawlogScanSource source(file.path());
		gbaram_fuzz::feedScans(source, 4);
	}
	catch (const std::exception&)
	{
		// A one-line error is the expected answer to a bad rawlog.
	}
	return 0;
}
