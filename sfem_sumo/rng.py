"""Standard normal numbers drawn ahead of time on a helper thread.

Drawing K = 20 samples of 12 steps for 500 agents needs 240,000 standard normals per 0.4 s tick,
about 1.2 ms of one core on the development machine: the largest single cost of a tick after the
forward pass. :class:`NormalStream` draws them in fixed-size chunks on a helper thread (torch
releases the GIL while it generates), one chunk ahead of what the loop has used, so on a machine
with a second core (which waits for SUMO anyway while the model runs) the loop takes numbers that
are already there.

The numbers are the generator's stream consumed in order, cut where the caller asks: the same
seed gives the same numbers whatever the request sizes and whether the helper thread is used.
"""

from __future__ import annotations

from concurrent.futures import Future, ThreadPoolExecutor

import torch


class NormalStream:
    """Float32 standard normals from ``generator``, in order, ``chunk`` at a time.

    Args:
        generator: the torch generator (seeded by the caller).
        chunk: numbers per draw (default 2^18: 1 MiB, one tick of 500 agents at K = 20).
        background: draw the next chunk on a helper thread while the current one is used.
    """

    def __init__(self, generator: torch.Generator, chunk: int = 1 << 18, background: bool = True):
        if chunk < 1:
            raise ValueError("chunk must be >= 1")
        self.generator = generator
        self.chunk = int(chunk)
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="sfem-normals") if background else None
        self._next: Future | None = None
        self._buffer = torch.empty(0)
        self._pos = 0

    def _draw(self) -> torch.Tensor:
        return torch.randn(self.chunk, generator=self.generator)

    def _take_chunk(self) -> torch.Tensor:
        if self._pool is None:
            return self._draw()
        chunk = self._next.result() if self._next is not None else self._draw()
        self._next = self._pool.submit(self._draw)  # the one after, while this one is used
        return chunk

    def take(self, shape: tuple[int, ...]) -> torch.Tensor:
        """The next ``prod(shape)`` numbers of the stream as a new tensor of ``shape``."""
        n = 1
        for s in shape:
            n *= int(s)
        parts = []
        while n > 0:
            if self._pos >= len(self._buffer):
                self._buffer, self._pos = self._take_chunk(), 0
            k = min(n, len(self._buffer) - self._pos)
            parts.append(self._buffer[self._pos : self._pos + k])
            self._pos += k
            n -= k
        flat = parts[0] if len(parts) == 1 else torch.cat(parts) if parts else torch.empty(0)
        return flat.reshape(shape)

    def close(self) -> None:
        """Stop the helper thread (a pending draw is finished first)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None

    def __del__(self):  # pragma: no cover - interpreter shutdown order varies
        try:
            self.close()
        except Exception:
            pass
