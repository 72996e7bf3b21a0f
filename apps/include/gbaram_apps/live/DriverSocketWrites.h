/* gbaram_apps — a laser driver writing to a TCP link the laser closed.
 *
 * MRPT 2.5's CClientTCPSocket::writeAsync (CHokuyoURG's commands over
 * Ethernet) calls send() without MSG_NOSIGNAL and, when send() fails,
 * waits for the socket to be writable and tries again, forever: a socket
 * the peer reset is always "writable". So with SIGPIPE at its default a
 * write to a closed link kills the program (exit 141), and with SIGPIPE
 * ignored (ignoreBrokenPipe) the driver's thread spins inside doProcess()
 * and never reconnects.
 *
 * This unit defines send() for the process. For the threads that asked for
 * it (guardDriverWrites: LidarSensor's sensor thread) it adds MSG_NOSIGNAL
 * and, when the peer has closed the link (EPIPE, ECONNRESET, ENOTCONN),
 * reports the bytes as written: they go nowhere, as into an unplugged
 * cable; writeAsync returns, the driver's next read finds the closed
 * socket, and LidarSensor re-creates the driver (link loss: reported,
 * reconnected with backoff). Every other thread, and every other error,
 * gets send() unchanged. */
#pragma once

#include <cstddef>

namespace gbaram_apps
{
/** Guards (or stops guarding) the calling thread's send() calls. */
void guardDriverWrites(bool on);

/** How many send() calls of the calling thread hit a closed link (and were
 * reported as written) so far. */
std::size_t brokenLinkWrites();

/** errno of the last of them (EPIPE, ECONNRESET or ENOTCONN), 0 if none. */
int lastBrokenLinkErrno();

}  // namespace gbaram_apps
