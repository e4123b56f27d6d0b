"""Objects through a pipe as one small header and raw numpy buffers (no copy into the pickle).

:func:`send` pickles with protocol 5 and ``buffer_callback``: every contiguous numpy array the
object holds (a :class:`~sfem_sumo.sim.snapshot.Snapshot`'s arrays, its
:class:`~sfem_sumo.sim.road.RoadContext`'s arrays, whatever fields they gain) travels as its own
raw buffer after the header, and :func:`recv` reads each one into a fresh writable
``bytearray`` that the array then uses. Pickle walks a dataclass's fields itself, so a field added
to ``Snapshot`` or ``RoadContext`` travels without a change here (``tests/test_pipeline.py``).
"""

from __future__ import annotations

import pickle
from multiprocessing.connection import Connection


def send(conn: Connection, kind: str, obj: object, extra: object = None) -> None:
    """Send ``(kind, obj, extra)``: ``obj`` with its numpy arrays out of band, ``extra`` in band."""
    buffers: list[pickle.PickleBuffer] = []
    header = pickle.dumps(obj, protocol=5, buffer_callback=buffers.append)
    views = [b.raw() for b in buffers]
    conn.send((kind, header, [v.nbytes for v in views], extra))
    for v in views:
        conn.send_bytes(v)


def recv_payload(conn: Connection, header: bytes, sizes: list[int]) -> object:
    """The object of a message whose ``(kind, header, sizes, extra)`` was just received."""
    buffers = []
    for n in sizes:
        buf = bytearray(n)
        if n:
            conn.recv_bytes_into(buf)
        else:
            conn.recv_bytes()
        buffers.append(buf)
    return pickle.loads(header, buffers=buffers)
