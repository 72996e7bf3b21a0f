/* tests/fuzz — see FuzzSupport.h. */
#include "FuzzSupport.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace gbaram_fuzz
{
MemFile::MemFile()
{
	fd_ = memfd_create("gbaram-fuzz", 0);
	if (fd_ < 0) throw std::runtime_error("memfd_create failed");
	path_ = "/proc/self/fd/" + std::to_string(fd_);
}

MemFile::~MemFile()
{
	if (fd_ >= 0) close(fd_);
}

void MemFile::assign(const uint8_t* data, std::size_t size)
{
	require(ftruncate(fd_, 0) == 0, "MemFile: ftruncate failed");
	std::size_t done = 0;
	while (done < size)
	{
		const ssize_t n = pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
		require(n > 0, "MemFile: pwrite failed");
		done += static_cast<std::size_t>(n);
	}
}

mrpt_gbaram::TGBARAMParams smallParams()
{
	mrpt_gbaram::TGBARAMParams p;
	p.builder.seed = 1;
	p.ssga.population = 12;
	p.ssga.offspring_per_generation = 4;
	p.ssga.max_offspring = 48;
	p.ssga.stall_generations = 4;
	// Coarse cells and short beams keep the grid small (a few 10^4 cells);
	// the poses, which decide where the grid grows, are left as read.
	p.grid.resolution = 0.2;
	p.grid.max_insert_range = 20;
	return p;
}

void feedScans(gbaram_apps::ScanSource& src, std::size_t maxScans)
{
	try
	{
		mrpt_gbaram::CMetricMapBuilderGBARAM builder(smallParams());
		builder.setMinLoggingLevel(mrpt::system::LVL_ERROR);
		gbaram_apps::ScanRecord rec;
		for (std::size_t i = 0; i < maxScans && src.next(rec); ++i)
		{
			require(rec.scan != nullptr, "ScanSource::next returned true without a scan");
			builder.processScan(*rec.scan, rec.odometry);
		}
	}
	catch (const std::exception&)
	{
	}
}

void require(bool ok, const char* what)
{
	if (ok) return;
	std::fprintf(stderr, "gbaram fuzz property failed: %s\n", what);
	std::abort();
}

}  // namespace gbaram_fuzz
