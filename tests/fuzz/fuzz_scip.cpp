/* libFuzzer harness: the SCIP 2.0 side of the project (gbaram_scip): the
 * number decoding (ScipCodec.h; what decodes must encode back to the same
 * characters) and the command interpreter of the emulator (ScipResponder),
 * one command a line, a few MD/MS scan messages when streaming starts.
 * Seeds: corpus/scip (command lines and encoded numbers). */
#include "FuzzSupport.h"

#include <gbaram_scip/ScipCodec.h>
#include <gbaram_scip/ScipResponder.h>

#include <stdexcept>
#include <string_view>

namespace
{
void checkDecode(std::string_view chars)
{
	uint32_t v = 0;
	try
	{
		v = gbaram_scip::decode(chars);
	}
	catch (const std::invalid_argument&)
	{
		return;
	}
	if (chars.size() < 2) return;
	gbaram_fuzz::require(
		gbaram_scip::encode(v, static_cast<int>(chars.size())) == chars,
		"SCIP encode(decode(s)) != s");
}

gbaram_scip::ScipScan fixedScan(const gbaram_scip::ScipDeviceInfo& dev)
{
	gbaram_scip::ScipScan s;
	s.ranges_mm.resize(dev.steps());
	for (std::size_t i = 0; i < s.ranges_mm.size(); ++i)
		s.ranges_mm[i] = static_cast<uint32_t>(i % 7 == 0 ? 5 : 1000 + 3 * i);
	s.timestamp_ms = 0xFFFFF0;
	return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	const std::string bytes = gbaram_fuzz::asString(data, size);
	const std::string_view all(bytes);
	for (std::size_t w = 1; w <= 4 && w <= all.size(); ++w) checkDecode(all.substr(0, w));

	gbaram_scip::ScipResponder responder;
	const auto scan = fixedScan(responder.device());
	std::size_t b = 0;
	while (b < bytes.size())
	{
		std::size_t e = bytes.find('\n', b);
		if (e == std::string::npos) e = bytes.size();
		try
		{
			responder.handle(bytes.substr(b, e - b), scan);
			for (int k = 0; k < 3 && responder.streaming(); ++k) responder.nextScanMessage(scan);
		}
		catch (const std::exception&)
		{
			gbaram_fuzz::require(false, "ScipResponder throws instead of an error status");
		}
		b = e + 1;
	}
	return 0;
}
