/* gbaram_test — a full disk, without a full disk: RLIMIT_FSIZE makes every
 * write() past a file size fail (short write, then EFBIG) in the kernel,
 * whatever library does the writing (POSIX write, stdio, iostreams, zlib,
 * libpng), as ENOSPC does on a full disk. SIGXFSZ, which the kernel also
 * sends, is ignored. */
#pragma once

#include <signal.h>
#include <sys/resource.h>

namespace gbaram_test
{
/** While it lives, no file of this process can grow past `bytes`. */
class FileSizeLimit
{
   public:
	explicit FileSizeLimit(rlim_t bytes)
	{
		struct sigaction ign = {};
		ign.sa_handler = SIG_IGN;
		sigemptyset(&ign.sa_mask);
		::sigaction(SIGXFSZ, &ign, &old_action_);
		::getrlimit(RLIMIT_FSIZE, &old_);
		rlimit r = old_;
		r.rlim_cur = bytes;
		::setrlimit(RLIMIT_FSIZE, &r);
	}
	~FileSizeLimit()
	{
		::setrlimit(RLIMIT_FSIZE, &old_);
		::sigaction(SIGXFSZ, &old_action_, nullptr);
	}
	FileSizeLimit(const FileSizeLimit&) = delete;
	FileSizeLimit& operator=(const FileSizeLimit&) = delete;

   private:
	rlimit old_{};
	struct sigaction old_action_ = {};
};

}  // namespace gbaram_test
