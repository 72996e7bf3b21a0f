/* gbaram_scip — what an emulated Hokuyo says about itself (the PP / VV / II
 * replies). Defaults are a UTM-30LX: 1081 steps over 270 deg, 0.25 deg a
 * step, 40 Hz. */
#pragma once

#include <cstdint>
#include <string>

namespace gbaram_scip
{
struct ScipDeviceInfo
{
	std::string vendor = "Hokuyo Automatic Co.,Ltd.";
	std::string product = "SOKUIKI Sensor TOP-URG UTM-30LX (gbaram scip-emulator)";
	std::string firmware = "1.20.00(09/Jan./2026)";
	std::string serial = "H0000001";
	std::string model = "UTM-30LX";
	uint32_t dmin_mm = 23;	//!< DMIN: shortest range [mm]
	uint32_t dmax_mm = 30000;  //!< DMAX: longest range [mm]
	uint32_t ares = 1440;  //!< ARES: steps per 360 deg
	uint32_t amin = 0, amax = 1080, afrt = 540;	 //!< first, last, front step
	uint32_t scan_rpm = 2400;  //!< SCAN: motor speed [rpm] (40 Hz)

	/** Number of steps AMIN..AMAX. */
	uint32_t steps() const { return amax - amin + 1; }
	/** The field of view CHokuyoURG reports for a full scan: steps * 2 pi /
	 * ARES (the driver counts one step too many: the true span of the beams
	 * is (steps - 1) * 2 pi / ARES). Scans served to the driver are
	 * simulated with this aperture, so that decoded scans match them. */
	double driverAperture() const;
	/** Throws std::invalid_argument naming the field when inconsistent. */
	void validate() const;

	/** This device with `steps` steps over ~270 deg: AMIN 0, AMAX steps-1,
	 * AFRT steps/2, ARES steps * 4/3 (rounded). */
	static ScipDeviceInfo ofSteps(uint32_t steps);
};

}  // namespace gbaram_scip
