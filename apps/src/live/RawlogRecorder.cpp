#include <gbaram_apps/live/RawlogRecorder.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace gbaram_apps
{
RawlogRecorder::RawlogRecorder(const std::string& path, double sync_period_s)
	: path_(path), sync_period_s_(sync_period_s)
{
	fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
	if (fd_ < 0) throw std::runtime_error("cannot create '" + path + "': " + std::strerror(errno));
	last_sync_ = std::chrono::steady_clock::now();
}

RawlogRecorder::~RawlogRecorder()
{
	if (fd_ >= 0)
	{
		::fdatasync(fd_);
		::close(fd_);
	}
}

void RawlogRecorder::append(const mrpt::serialization::CSerializable& obj)
{
	mrpt::io::CMemoryStream buf;
	auto ar = mrpt::serialization::archiveFrom(buf);
	ar << obj;
	const auto* p = static_cast<const char*>(buf.getRawBufferData());
	std::size_t left = static_cast<std::size_t>(buf.getTotalBytesCount());
	while (left > 0)
	{
		const ssize_t n = ::write(fd_, p, left);
		if (n < 0)
		{
			if (errno == EINTR) continue;
			throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
		}
		p += n;
		left -= static_cast<std::size_t>(n);
	}
	count_++;
	const auto now = std::chrono::steady_clock::now();
	if (std::chrono::duration<double>(now - last_sync_).count() >= sync_period_s_)
	{
		::fdatasync(fd_);
		last_sync_ = now;
	}
}

void RawlogRecorder::sync()
{
	::fdatasync(fd_);
	last_sync_ = std::chrono::steady_clock::now();
}

}  // namespace gbaram_apps
