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

std::string RawlogRecorder::error() const
{
	return stopped_ ? error_ : std::string();
}

void RawlogRecorder::fail(const std::string& what, int err)
{
	// Drop the partial entry: the file ends with its last complete one.
	// (Shrinking a file needs no free space.)
	if (::ftruncate(fd_, static_cast<off_t>(good_bytes_)) == 0) ::fdatasync(fd_);
	error_ = path_ + ": " + what + " after " + std::to_string(count_.load()) +
		" entries: " + std::strerror(err);
	stopped_ = true;
}

bool RawlogRecorder::append(const mrpt::serialization::CSerializable& obj)
{
	if (stopped_) return false;
	mrpt::io::CMemoryStream buf;
	auto ar = mrpt::serialization::archiveFrom(buf);
	ar << obj;
	const auto* p = static_cast<const char*>(buf.getRawBufferData());
	const std::size_t size = static_cast<std::size_t>(buf.getTotalBytesCount());
	std::size_t left = size;
	while (left > 0)
	{
		const ssize_t n = ::write(fd_, p, left);
		if (n < 0 && errno == EINTR) continue;
		if (n <= 0)
		{
			fail("write failed", n < 0 ? errno : EIO);
			return false;
		}
		p += n;
		left -= static_cast<std::size_t>(n);
	}
	good_bytes_ += static_cast<long long>(size);
	count_++;
	const auto now = std::chrono::steady_clock::now();
	if (std::chrono::duration<double>(now - last_sync_).count() >= sync_period_s_) sync();
	return !stopped_;
}

void RawlogRecorder::sync()
{
	if (stopped_) return;
	if (::fdatasync(fd_) != 0 && errno != EINVAL) fail("fdatasync failed", errno);
	last_sync_ = std::chrono::steady_clock::now();
}

}  // namespace gbaram_apps
