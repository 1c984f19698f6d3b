"""Live outputs in a child process: the run only copies each row into a pipe; formatting and sending
overlap the simulation on another core.

Owns the child's life and the two pipes between the processes. The child is forked when the outputs
open (it inherits the outputs as they were built, opens them, and says whether that worked; an
open error is raised again in the parent). A run's recorder keeps its logs in memory the child
shares (log_memory: an anonymous shared mapping made before the fork), so a logged row costs the
parent one 4-float message in the pipe: kind, row, t_s, the wall time of the handoff (after a
message with the logs' layout). Rows handed on one at a time (frame(), as a replay does) are
copied into the next slot of a ring of shared memory instead (a layout message with the variable
names and the ring's slots first, and again if they change); the child copies the slot out and
counts it as free (a counter in the ring's first bytes, which the parent waits on when the ring is
full). The child takes the frames waiting in the pipe together (up to HOLD_FRAMES), hands them to
each output at once (its frames(), else frame() by frame) and sends them; when the pipe closes
(the parent's close(), or the parent's death) it closes the outputs and reports back their
counters and how late frames went out. A frame larger than the ring goes through the pipe itself
(kind, payload size, t_s, handoff, then the values).

The child never outlives the parent: it exits on the pipe's end of file, it checks that its parent
is still there while idle, it ignores Ctrl-C (the parent decides: close() drains, a second Ctrl-C
kills the child), and the parent kills it at exit if it was never closed. An output that fails in
the child is dropped with one line and the run goes on; so does the run if the child dies.
"""

from __future__ import annotations

import atexit
import mmap
import os
import pickle
import select
import signal
import struct
import sys
import threading
import time

import numpy as np

from experiments.analysis.live import meta as M
from experiments.analysis.export import enu_to_geodetic
from experiments.analysis.live.pacing import LAG_ABS_S, LAG_REL

_LAYOUT, _FRAME, _SLOT, _LOG, _ROW = 1.0, 2.0, 3.0, 4.0, 5.0
_HEADER = 4  # float64s: kind, payload size (floats or bytes) or slot, t_s, handoff wall time
_PIPE_BYTES = 1 << 20  # the most frames the run may be ahead of the child (Linux; the kernel default elsewhere)
RING_BYTES = 1 << 20  # the shared ring's frames: the most the run may be ahead of the child
RING_SLOTS = 64  # at most this many frames in the ring
_RING_WAIT_S = 0.0002  # how often a run that is a ring ahead of the child looks again
POLL_S = 0.01  # at --speed 0 the child takes the frames in batches, this often
HOLD_FRAMES = 16  # at most this many frames handed to the outputs at once, when the run is ahead
CLOSE_TIMEOUT_S = 30.0  # what close() waits for the child to drain and close before killing it
EXIT_TIMEOUT_S = 5.0  # a child that has closed and reported is given this long to exit before it is killed
_open_fds: set[int] = set()  # parent-side pipe ends of every live child: a later child closes them


def can_fork() -> bool:
    return hasattr(os, "fork") and sys.platform != "darwin"


def _write_all(fd: int, data) -> None:
    view = memoryview(data).cast("B")
    while view:
        n = os.write(fd, view)
        view = view[n:]


def _read_exact(fd: int, n: int, into: memoryview | None = None, idle=None, empty=None) -> memoryview | None:
    """n bytes from fd, or None at end of file (also after a partial message). idle(): called every
    second while nothing comes (the child's check that its parent lives); empty(): called instead
    of waiting when nothing has come yet (it waits itself)."""
    buf = into if into is not None else memoryview(bytearray(n))
    got = 0
    while got < n:
        try:
            k = os.readv(fd, [buf[got:n]])
        except BlockingIOError:
            if got == 0 and empty is not None:
                empty()
            elif not select.select([fd], [], [], 1.0)[0] and idle is not None:
                idle()
            continue
        if k == 0:
            return None
        got += k
    return buf


def _send_msg(fd: int, obj) -> None:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    _write_all(fd, struct.pack("<Q", len(data)) + data)


def _recv_msg(fd: int, timeout_s: float | None = None):
    """The next pickled message, or None at end of file or after timeout_s."""
    end = None if timeout_s is None else time.monotonic() + timeout_s
    out = bytearray()
    need = 8
    size = None
    while True:
        if end is not None:
            left = end - time.monotonic()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                return None
        chunk = os.read(fd, need - len(out))
        if not chunk:
            return None
        out += chunk
        if len(out) == need:
            if size is None:
                size = struct.unpack("<Q", out)[0]
                out, need = bytearray(), size
                if size == 0:
                    return pickle.loads(b"")
            else:
                return pickle.loads(bytes(out))


def _public(out) -> dict:
    """An output's public plain attributes (ports, counters): what the parent's copy is told."""
    return {k: v for k, v in vars(out).items()
            if not k.startswith("_") and isinstance(v, (bool, int, float, str)) and not isinstance(v, np.generic)}


class ChildOutputs:
    """Several LiveOutputs run in a forked child; frame() costs the parent one copy and one write.

    After close(): stats = {"frames", "max_delay_s" (handoff to sent, wall seconds), "first_sent",
    "last_sent" (perf_counter wall times of the first and last frame sent), "first_t", "last_t",
    "cpu_s" (the child's user + system CPU from its fork to its report)}, and
    the parent's output objects carry the child's public counters (frames_sent, port, ...)."""

    def __init__(self, outputs, speed: float = 0.0, out=None) -> None:
        self.outputs = list(outputs)
        self.speed = float(speed)
        self._out = out
        self.pid: int | None = None
        self._w: int | None = None
        self._r: int | None = None
        self._names = None
        self._broken = False
        self._ring = None
        self._put = 0  # frames put in the ring
        self._slots = None
        self._memory = None  # the shared mapping the recorder's logs are in (log_memory)
        self._log = None  # (names, logs, edge_log, layout message) once attach_log has them in _memory
        self._row_head = np.array([_ROW, 0.0, 0.0, 0.0])
        self.stats: dict = {}

    # ---- parent ---------------------------------------------------------------------------------
    def log_memory(self, nbytes: int):
        """Shared memory for the run's logs (the recorder asks before the child is forked): the child
        reads the rows where they are written."""
        if self.pid is not None or nbytes <= 0:
            return None
        self._memory = mmap.mmap(-1, nbytes)  # anonymous and shared; pages are backed once touched
        return self._memory

    def attach_log(self, logs: dict, edge_log) -> None:
        """The recorder's logs: rows are then handed on by index (logged) if they are in log_memory's
        mapping, else copied (frame)."""
        arrays = list(logs.values()) + [edge_log]
        offsets = None
        if self._memory is not None:
            base = np.frombuffer(self._memory, dtype=np.uint8).ctypes.data
            offsets = [a.ctypes.data - base for a in arrays]
            if not all(0 <= o and o + a.nbytes <= len(self._memory) and a.flags.c_contiguous
                       for o, a in zip(offsets, arrays)):
                offsets = None
        names = list(logs)
        lay = None
        if offsets is not None:
            lay = pickle.dumps((names, [a.shape for a in arrays], offsets), protocol=pickle.HIGHEST_PROTOCOL)
        self._log = (names, logs, edge_log, lay)
        if lay is not None and self._w is not None:
            self._send_log_layout()

    def _send_log_layout(self) -> None:
        lay = self._log[3]
        _write_all(self._w, np.array([_LOG, len(lay), 0.0, 0.0]).tobytes() + lay)

    def logged(self, i: int, t_s: float) -> None:
        """Row i of the attached logs is whole (its time t_s)."""
        if self._broken or self._w is None:
            return
        names, logs, edge_log, lay = self._log
        if lay is None:
            self.frame(t_s, {name: logs[name][i] for name in names}, edge_log[i])
            return
        head = self._row_head
        head[1], head[2], head[3] = i, t_s, time.perf_counter()
        try:
            os.write(self._w, head)  # 32 bytes: one atomic write into a pipe
        except BrokenPipeError:
            self._broken = True
            print("live: the output process stopped; the run goes on without live output",
                  file=self._out or sys.stderr, flush=True)

    def open(self, meta: dict) -> None:
        r_data, w_data = os.pipe()
        r_back, w_back = os.pipe()
        try:
            import fcntl

            fcntl.fcntl(w_data, getattr(fcntl, "F_SETPIPE_SZ", 1031), _PIPE_BYTES)
        except (ImportError, OSError):
            pass
        for f in (sys.stdout, sys.stderr):
            try:
                f.flush()
            except (AttributeError, ValueError, OSError):
                pass
        # the ring: anonymous and shared, so the forked child sees the parent's writes (pages are only
        # backed once touched); the first 8 bytes count the frames the child has taken out of it
        ring = mmap.mmap(-1, RING_BYTES + 8)
        self._ring = ring
        self._taken = np.frombuffer(ring, dtype=np.int64, count=1)
        pid = os.fork()
        if pid == 0:  # the child: never returns into the parent's code
            code = 1
            try:
                signal.signal(signal.SIGINT, signal.SIG_IGN)
                signal.signal(signal.SIGTERM, signal.SIG_DFL)
                for fd in list(_open_fds) + [w_data, r_back]:
                    try:
                        os.close(fd)
                    except OSError:
                        pass
                code = _child(self.outputs, meta, r_data, w_back, self.speed, self._out, ring, self._memory)
            except SystemExit:
                code = 0
            except BaseException:  # noqa: BLE001 - the child reports and exits, whatever happened
                try:
                    import traceback

                    traceback.print_exc()
                except BaseException:  # noqa: BLE001
                    pass
            finally:
                os._exit(code)
        os.close(r_data)
        os.close(w_back)
        self.pid, self._w, self._r = pid, w_data, r_back
        _open_fds.update((w_data, r_back))
        atexit.register(self._kill)
        try:
            reply = _recv_msg(r_back)
        except BaseException:
            self._kill()
            raise
        if reply is None or reply[0] != "opened":
            self._kill()
            if reply is not None and isinstance(reply[1], BaseException):
                raise reply[1]
            raise RuntimeError("live: the output process stopped while opening the outputs"
                               + (f": {reply[1]}" if reply is not None else ""))
        for o, attrs in zip(self.outputs, reply[1]):
            _set_attrs(o, attrs)
        if self._log is not None and self._log[3] is not None:
            self._send_log_layout()

    def _layout(self, rows: dict, edge_error_rad) -> None:
        names = list(rows)
        sizes = [int(np.size(rows[k])) for k in names]
        n_edges = int(np.size(edge_error_rad))
        total = sum(sizes) + n_edges
        self._buf = np.empty(_HEADER + total)
        self._buf[0], self._buf[1] = _FRAME, total
        self._copies = []
        j = _HEADER
        for k, s in zip(names, sizes):
            self._copies.append((k, self._buf[j:j + s]))
            j += s
        self._edges = self._buf[j:j + n_edges]
        self._payload = self._buf[_HEADER:]
        self._order = names
        self._names = set(names)
        # the ring's slots for this layout, once the child has taken every frame of the last one
        self._wait_ring(0)
        slots = min(RING_SLOTS, RING_BYTES // max(8 * total, 1)) if self._ring is not None else 0
        self._slots = np.frombuffer(self._ring, dtype=float, count=slots * total, offset=8).reshape(slots, total) \
            if slots else None
        self._head = np.array([_SLOT, 0.0, 0.0, 0.0])
        lay = pickle.dumps((names, sizes, n_edges, slots), protocol=pickle.HIGHEST_PROTOCOL)
        head = np.array([_LAYOUT, len(lay), 0.0, 0.0])
        _write_all(self._w, head.tobytes() + lay)

    def _wait_ring(self, ahead: int) -> None:
        """Until the child has taken all but `ahead` of the frames put in the ring (it counts them in
        the ring's first bytes); the back pipe wakes this up if the child ends meanwhile."""
        while self._put - int(self._taken[0]) > ahead:
            if select.select([self._r], [], [], _RING_WAIT_S)[0]:  # the child ended (or spoke): the pipe tells
                raise BrokenPipeError

    def frame(self, t_s: float, rows: dict, edge_error_rad) -> None:
        if self._broken or self._w is None:
            return
        try:
            if self._names is None or rows.keys() != self._names:
                self._layout(rows, edge_error_rad)
            if self._slots is not None:
                slots = self._slots
                k = len(slots)
                if self._put - int(self._taken[0]) >= k:
                    self._wait_ring(k - 1)
                slot = slots[self._put % k]
                try:  # as below, straight into the ring's next slot
                    np.concatenate([rows[key] for key in self._order] + [edge_error_rad], out=slot)
                except ValueError:
                    self._layout(rows, edge_error_rad)
                    self.frame(t_s, rows, edge_error_rad)
                    return
                head = self._head
                head[1], head[2], head[3] = self._put % k, t_s, time.perf_counter()
                self._put += 1
                _write_all(self._w, head)
                return
            try:
                # every row and the edge errors into the message in one call (a copy per variable cost
                # 2-3x as much at 3 aircraft); a run's rows keep their lengths (the recorder's logs are
                # allocated once), and a change of the total is caught here
                np.concatenate([rows[k] for k in self._order] + [edge_error_rad], out=self._payload)
            except ValueError:  # a variable changed its length: a new layout
                self._layout(rows, edge_error_rad)
                for k, dst in self._copies:
                    np.copyto(dst, rows[k])
                np.copyto(self._edges, edge_error_rad)
            self._buf[2] = t_s
            self._buf[3] = time.perf_counter()
            _write_all(self._w, self._buf)
        except BrokenPipeError:
            self._broken = True
            print("live: the output process stopped; the run goes on without live output",
                  file=self._out or sys.stderr, flush=True)
        except BaseException:
            self._broken = True  # a partial message (Ctrl-C in a write): the child sees the end of it
            raise

    def close(self) -> None:
        if self.pid is None:
            return
        try:
            if self._w is not None:
                os.close(self._w)
                _open_fds.discard(self._w)
                self._w = None
            reply = _recv_msg(self._r, CLOSE_TIMEOUT_S)
            if reply is None:
                print(f"live: the output process did not close within {CLOSE_TIMEOUT_S:g} s; stopped",
                      file=self._out or sys.stderr, flush=True)
            elif reply[0] == "closed":
                for o, attrs in zip(self.outputs, reply[1]):
                    _set_attrs(o, attrs)
                self.stats = reply[2]
                # the child has closed everything and is exiting: the run does not wait for the kernel
                # to take down its copy of the run's memory (5-15 ms at 100 aircraft); a thread reaps it
                pid, self.pid = self.pid, None
                threading.Thread(target=_reap, args=(pid,), name="live-reap", daemon=True).start()
        finally:
            self._kill()

    def _kill(self) -> None:
        """Stop the child now (if it still runs) and reap it; close the parent's pipe ends."""
        atexit.unregister(self._kill)
        for name in ("_w", "_r"):
            fd = getattr(self, name)
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
                _open_fds.discard(fd)
                setattr(self, name, None)
        pid, self.pid = self.pid, None
        if pid is None:
            return
        try:
            if os.waitpid(pid, os.WNOHANG) == (0, 0):
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
        except ChildProcessError:
            pass
        except OSError:
            pass


def _reap(pid: int) -> None:
    """Wait for a child that said it closed to exit (killed after EXIT_TIMEOUT_S)."""
    end = time.monotonic() + EXIT_TIMEOUT_S
    try:
        while time.monotonic() < end:
            if os.waitpid(pid, os.WNOHANG) != (0, 0):
                return
            time.sleep(0.002)
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    except OSError:  # reaped elsewhere, or gone
        pass


def _set_attrs(o, attrs: dict) -> None:
    for k, v in attrs.items():
        try:
            setattr(o, k, v)
        except AttributeError:
            pass


# ---- child ----------------------------------------------------------------------------------------
def _child(outputs, meta, r: int, w: int, speed: float, out, ring=None, memory=None) -> int:
    ppid = os.getppid()

    def idle():
        if os.getppid() != ppid:  # the parent is gone (its pipe end was held elsewhere)
            raise SystemExit(0)

    opened = []
    try:
        for o in outputs:
            o.open(meta)
            opened.append(o)
    except BaseException as err:  # noqa: BLE001 - raised again in the parent
        for o in opened:
            _quiet_close(o)
        try:
            pickle.dumps(err)
        except Exception:  # noqa: BLE001
            err = RuntimeError(str(err))
        _send_msg(w, ("failed", err))
        return 0
    _send_msg(w, ("opened", [_public(o) for o in outputs]))
    os.set_blocking(r, False)
    live = list(outputs)
    for o in live:
        if hasattr(o, "hold"):
            o.hold = False  # a batch is sent whole at the end of the call
    head = np.empty(_HEADER)
    head_view = memoryview(head).cast("B")
    peek = np.empty(_HEADER)
    peek_view = memoryview(peek).cast("B")
    buf = rows = err_view = slots = None  # the ring's or the pipe's frames: a (HOLD_FRAMES, total) batch
    log = None  # the run's logs in shared memory: (rows by name, edge log)
    taken = np.frombuffer(ring, dtype=np.int64, count=1) if ring is not None else None
    try:
        origin = M.origin(meta)
    except Exception:  # noqa: BLE001 - then each output converts for itself
        origin = None
    stats = {"frames": 0, "max_delay_s": 0.0, "first_sent": None, "last_sent": None, "first_t": None, "last_t": None}
    reported = False
    t_batch = np.empty(HOLD_FRAMES)
    h_batch = np.empty(HOLD_FRAMES)

    def empty():
        """Nothing in the pipe: at speed 0 nap (the run fills the pipe meanwhile, the next batch is
        larger, and the run is not woken out of its core at every frame), else wait for the next frame."""
        if speed == 0.0:
            time.sleep(POLL_S)
            idle()
        elif not select.select([r], [], [], 1.0)[0]:
            idle()

    def next_header() -> bool:
        """The next message's header into peek if one is waiting now (completed if it came in part)."""
        try:
            k = os.readv(r, [peek_view])
        except BlockingIOError:
            return False
        if k == 0:
            return False  # end of file: the main read sees it
        if k < peek_view.nbytes and _read_exact(r, peek_view.nbytes - k, peek_view[k:], idle) is None:
            return False
        return True

    def deliver(n: int, batch_rows: dict, edges) -> None:
        ts = t_batch[:n]
        if geo and len(live) > 1:
            batch_rows[M.GEODETIC] = (origin, enu_to_geodetic(batch_rows["east_m"], batch_rows["north_m"],
                                                              batch_rows["up_m"], origin))
        for o in list(live):
            try:
                many = getattr(o, "frames", None)
                if many is not None:
                    many(ts, batch_rows, edges)
                    continue
                for k in range(n):
                    if hasattr(o, "hold"):
                        o.hold = k < n - 1
                    o.frame(float(ts[k]), {name: v[k] if name != M.GEODETIC else
                                           (v[0], tuple(x[k] for x in v[1])) for name, v in batch_rows.items()},
                            edges[k])
            except Exception as e:  # noqa: BLE001 - one output failing never stops the run
                live.remove(o)
                print(f"live: {type(o).__name__} stopped: {e}; the run goes on", file=out or sys.stderr, flush=True)

    have = False  # a header read ahead (in peek) and not yet handled
    geo = False
    try:
        while True:
            if have:
                head[:] = peek
                have = False
            elif _read_exact(r, head_view.nbytes, head_view, idle, empty) is None:
                break
            kind, size = head[0], int(head[1])
            if kind in (_LAYOUT, _LOG):
                lay = _read_exact(r, size, idle=idle)
                if lay is None:
                    break
                if kind == _LOG:
                    names, shapes, offsets = pickle.loads(bytes(lay))
                    arrays = [np.frombuffer(memory, dtype=float, count=int(np.prod(sh)), offset=o).reshape(sh)
                              for sh, o in zip(shapes, offsets)]
                    log = (dict(zip(names, arrays[:-1])), arrays[-1])
                    geo = origin is not None and all(k in log[0] for k in ("east_m", "north_m", "up_m"))
                    continue
                names, sizes, n_edges, n_slots = pickle.loads(bytes(lay))
                total = sum(sizes) + n_edges
                buf = np.empty((HOLD_FRAMES, total))
                slots = np.frombuffer(ring, dtype=float, count=n_slots * total, offset=8).reshape(n_slots, total) \
                    if n_slots else None
                rows, j = {}, 0
                for k, s in zip(names, sizes):
                    rows[k] = (j, j + s)
                    j += s
                err_view = (j, j + n_edges)
                # the outputs' common geodetic conversion, once a batch for all of them (meta.geodetic)
                geo = origin is not None and all(k in rows for k in ("east_m", "north_m", "up_m"))
                continue
            # a frame: it and the frames of its kind waiting after it are one batch
            t_batch[0], h_batch[0] = head[2], head[3]
            n = 1
            if kind == _ROW and log is not None:
                first = size
                while n < HOLD_FRAMES and next_header():
                    if peek[0] != _ROW or int(peek[1]) != first + n:
                        have = True
                        break
                    t_batch[n], h_batch[n] = peek[2], peek[3]
                    n += 1
                batch_rows = {name: v[first:first + n] for name, v in log[0].items()}
                edges = log[1][first:first + n]
            elif kind == _SLOT and slots is not None and 0 <= size < len(slots):
                np.copyto(buf[0], slots[size])
                while n < HOLD_FRAMES and next_header():
                    if peek[0] != _SLOT or not 0 <= int(peek[1]) < len(slots):
                        have = True
                        break
                    np.copyto(buf[n], slots[int(peek[1])])
                    t_batch[n], h_batch[n] = peek[2], peek[3]
                    n += 1
                taken[0] += n  # the slots are the parent's again
                batch_rows = {name: buf[:n, a:b] for name, (a, b) in rows.items()}
                edges = buf[:n, err_view[0]:err_view[1]]
            elif kind == _FRAME and buf is not None and size == buf.shape[1] and \
                    _read_exact(r, buf[0].nbytes, memoryview(buf[0]).cast("B"), idle) is not None:
                batch_rows = {name: buf[:1, a:b] for name, (a, b) in rows.items()}
                edges = buf[:1, err_view[0]:err_view[1]]
            else:
                break
            deliver(n, batch_rows, edges)
            now = time.perf_counter()
            if stats["first_sent"] is None:
                stats["first_sent"], stats["first_t"] = now, float(t_batch[0])
            stats["last_sent"], stats["last_t"] = now, float(t_batch[n - 1])
            stats["frames"] += n
            delays = now - h_batch[:n]
            k = int(np.argmax(delays))
            delay, t_s = float(delays[k]), float(t_batch[k])
            stats["max_delay_s"] = max(stats["max_delay_s"], delay)
            if speed > 0.0 and not reported and delay > LAG_ABS_S \
                    and delay > LAG_REL * (t_s - stats["first_t"]) / speed:
                reported = True
                print(f"live: the outputs cannot keep up with --speed {speed:g}: frames go out {delay:.2f} s after "
                      f"the run logs them (t = {t_s:.1f} s)", file=out or sys.stderr, flush=True)
    finally:
        for o in outputs:
            if hasattr(o, "hold"):
                o.hold = False
            _quiet_close(o)
    cpu = os.times()
    stats["cpu_s"] = cpu.user + cpu.system
    try:
        _send_msg(w, ("closed", [_public(o) for o in outputs], stats))
    except OSError:
        pass
    return 0


def _quiet_close(o) -> None:
    try:
        o.close()
    except Exception as e:  # noqa: BLE001
        print(f"live: closing {type(o).__name__}: {e}", file=sys.stderr, flush=True)
