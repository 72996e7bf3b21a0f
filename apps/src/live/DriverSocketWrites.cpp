#include <gbaram_apps/live/DriverSocketWrites.h>

#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>

namespace
{
thread_local bool t_guarded = false;
thread_local std::size_t t_broken = 0;
thread_local int t_last_errno = 0;

ssize_t sendSyscall(int fd, const void* buf, size_t len, int flags)
{
	return static_cast<ssize_t>(::syscall(SYS_sendto, fd, buf, len, flags, nullptr, 0));
}
}  // namespace

namespace gbaram_apps
{
void guardDriverWrites(bool on)
{
	t_guarded = on;
}

std::size_t brokenLinkWrites()
{
	return t_broken;
}

int lastBrokenLinkErrno()
{
	return t_last_errno;
}

}  // namespace gbaram_apps

/** send(2) for the whole process (DriverSocketWrites.h): the same system
 * call; for guarded threads MSG_NOSIGNAL, and a closed link counts as
 * written. */
extern "C" ssize_t send(int fd, const void* buf, size_t len, int flags)
{
	if (!t_guarded) return sendSyscall(fd, buf, len, flags);
	const ssize_t n = sendSyscall(fd, buf, len, flags | MSG_NOSIGNAL);
	if (n >= 0 || (errno != EPIPE && errno != ECONNRESET && errno != ENOTCONN)) return n;
	t_last_errno = errno;
	t_broken++;
	return static_cast<ssize_t>(len);
}
