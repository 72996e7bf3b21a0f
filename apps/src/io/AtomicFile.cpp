#include <gbaram_apps/io/AtomicFile.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
std::runtime_error sysError(const std::string& what)
{
	return std::runtime_error(what + ": " + std::strerror(errno));
}

/** fsync of a file or folder opened read-only. */
void syncPath(const std::string& p, bool folder)
{
	const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
	if (fd < 0) throw sysError(std::string("cannot open ") + (folder ? "the folder" : "it"));
	if (::fsync(fd) != 0 && errno != EINVAL)  // EINVAL: no fsync on this file system
	{
		const int e = errno;
		::close(fd);
		errno = e;
		throw sysError(folder ? "fsync of the folder failed" : "fsync failed");
	}
	::close(fd);
}

/** Creates `file`, writes all of `bytes`, fsyncs and closes it; throws at
 * the first call that fails. */
void writeFileChecked(const std::string& file, const std::string& bytes)
{
	const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
	if (fd < 0) throw sysError("cannot create the temporary file");
	const char* p = bytes.data();
	std::size_t left = bytes.size();
	while (left > 0)
	{
		const ssize_t n = ::write(fd, p, left);
		if (n < 0 && errno == EINTR) continue;
		if (n <= 0)
		{
			const int e = n < 0 ? errno : EIO;
			::close(fd);
			errno = e;
			throw sysError(
				"write failed after " + std::to_string(bytes.size() - left) + " of " +
				std::to_string(bytes.size()) + " bytes");
		}
		p += n;
		left -= static_cast<std::size_t>(n);
	}
	if (::fsync(fd) != 0 && errno != EINVAL)
	{
		const int e = errno;
		::close(fd);
		errno = e;
		throw sysError("fsync failed");
	}
	if (::close(fd) != 0) throw sysError("close failed");
}
}  // namespace

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write)
{
	const fs::path target(path);
	const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
	// keep the extension (".png", ".gz") at the end of the temporary name
	const fs::path tmp = folder /
		(".tmp." + std::to_string(::getpid()) + "." + target.filename().string());
	try
	{
		write(tmp.string());
		std::error_code ec;
		if (!fs::exists(tmp, ec)) throw std::runtime_error("nothing was written");
		syncPath(tmp.string(), false);
		if (std::rename(tmp.c_str(), target.c_str()) != 0) throw sysError("rename failed");
	}
	catch (const std::exception& e)
	{
		std::error_code ec;
		fs::remove(tmp, ec);
		throw std::runtime_error("cannot write '" + path + "': " + e.what());
	}
	try
	{
		syncPath(folder.string(), true);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error("cannot write '" + path + "': " + e.what());
	}
}

void writeBytesAtomically(const std::string& path, const std::string& bytes)
{
	writeAtomically(path, [&](const std::string& tmp) { writeFileChecked(tmp, bytes); });
}

void writeTextAtomically(const std::string& path, const std::string& text)
{
	writeBytesAtomically(path, text);
}

std::string gzipBytes(const void* data, std::size_t size, int level)
{
	if (size > UINT_MAX / 2) throw std::runtime_error("zlib: too much data for one block");
	z_stream z{};
	// windowBits 15 + 16: a gzip header and trailer (as gzopen writes).
	if (deflateInit2(&z, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
		throw std::runtime_error("zlib: deflateInit2 failed");
	std::string out(deflateBound(&z, static_cast<uLong>(size)), '\0');
	z.next_in = static_cast<Bytef*>(const_cast<void*>(data));
	z.avail_in = static_cast<uInt>(size);
	z.next_out = reinterpret_cast<Bytef*>(out.data());
	z.avail_out = static_cast<uInt>(out.size());
	const int rc = deflate(&z, Z_FINISH);
	const uLong n = z.total_out;
	deflateEnd(&z);
	if (rc != Z_STREAM_END)
		throw std::runtime_error("zlib: deflate failed (" + std::to_string(rc) + ")");
	out.resize(n);
	return out;
}

void writeGzAtomically(const std::string& path, const mrpt::serialization::CSerializable& obj)
{
	std::string gz;
	try
	{
		mrpt::io::CMemoryStream buf;
		mrpt::serialization::archiveFrom(buf) << obj;
		gz = gzipBytes(buf.getRawBufferData(), static_cast<std::size_t>(buf.getTotalBytesCount()));
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error("cannot write '" + path + "': " + e.what());
	}
	writeBytesAtomically(path, gz);
}

}  // namespace gbaram_apps
