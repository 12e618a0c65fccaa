"""Is there a Dask scheduler at an address? Asked before a sweep starts, in seconds.

``distributed.Client`` on an address where nothing listens retries for its
whole connect timeout (about 30 s) and ends in a traceback; on a server that is
not Dask (SSH, a web server) it reads the first bytes as a frame length and
tries to allocate exabytes. :func:`probe_scheduler` opens one TCP connection
and reads the 8-byte frame length a Dask scheduler sends at once (its
handshake, about 60 bytes): nothing listening, no answer, or an implausible
length are one-line :class:`ValueError`\\ s naming the address. Only ``tcp://``
addresses (and ``host:port``) are probed; others go to Dask as they are.
"""

from __future__ import annotations

import socket
import struct

#: a Dask handshake frame is well below this (bytes); more means another protocol
MAX_HANDSHAKE = 1024**2


def split_address(address: str) -> tuple[str, str, int] | None:
    """``(scheme, host, port)`` of a TCP scheduler address, None for other schemes."""
    text = address.strip()
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    if scheme != "tcp":
        return None
    host, colon, port = rest.rpartition(":")
    if not colon:
        host, port = rest, "8786"
    host = host.strip("[]")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise ValueError(f"scheduler address {address[:200]!r} is not of the form "
                         "tcp://HOST:PORT (e.g. tcp://127.0.0.1:8786)")
    return scheme, host, int(port)


def probe_scheduler(address: str, timeout: float = 5.0) -> None:
    """Return if ``address`` answers like a Dask scheduler, else raise ValueError."""
    parts = split_address(address)
    if parts is None:
        return
    _, host, port = parts
    where = f"scheduler {address[:200]}"
    try:
        sock = socket.create_connection((host, port), timeout=timeout)
    except ConnectionRefusedError:
        raise ValueError(f"{where}: nothing listens there (connection refused); start a "
                         "scheduler (dask scheduler) or check the address") from None
    except socket.gaierror as e:
        raise ValueError(f"{where}: host {host!r} not found ({e.strerror})") from None
    except TimeoutError:
        raise ValueError(f"{where}: no answer within {timeout:g} s (a firewall, or the "
                         "wrong host)") from None
    except OSError as e:
        raise ValueError(f"{where}: cannot connect ({e.strerror or e})") from None
    with sock:
        sock.settimeout(timeout)
        data = b""
        try:
            while len(data) < 8:
                chunk = sock.recv(8 - len(data))
                if not chunk:
                    break
                data += chunk
        except TimeoutError:
            pass
        except OSError as e:
            raise ValueError(f"{where}: the connection failed ({e.strerror or e})") from None
    if len(data) < 8:
        raise ValueError(f"{where}: the server there is not a Dask scheduler (no Dask "
                         f"handshake within {timeout:g} s)")
    (n,) = struct.unpack("<Q", data)
    if not 0 < n <= MAX_HANDSHAKE:
        raise ValueError(f"{where}: the server there is not a Dask scheduler (it speaks "
                         "another protocol)")
