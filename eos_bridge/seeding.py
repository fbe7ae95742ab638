"""Seeded normal draws: ``numpy.random.default_rng(seed).standard_normal(4)``, bit for bit.

The simulated EP1 (:func:`eos_bridge.sim.ep1_probe`) draws four normals from a
generator seeded by the probe's own seed.  Building that generator
(``default_rng(seed)``: a SeedSequence, its hash, a PCG64) is most of the cost of a
reading; here the same seeding is done for a block of 64 consecutive seeds at once
with numpy's uint32 arithmetic (SeedSequence's hash constants do not depend on the
data; a run's probes take consecutive seeds), and the draws come from one reused
Generator (one per thread) whose PCG64 state is set to the seed's.
tests/test_rare.py and tests/test_kernels.py check the result against
``default_rng`` bit for bit.
"""

from __future__ import annotations

import threading

import numpy as np

__all__ = ["seeded_normals"]


_M32 = 0xFFFFFFFF
_M128 = (1 << 128) - 1
_INIT_A, _MULT_A, _INIT_B, _MULT_B = 0x43B0D7E5, 0x931E8875, 0x8B51F9DD, 0x58F38DED
_MIX_L, _MIX_R = 0xCA01F9DD, 0x4973F715
_PCG_MULT = 0x2360ED051FC65DA44385DF649FCCF645
_BLOCK = 64


def _hash_consts(start: int, mult: int, n: int) -> list:
    """The hash constants SeedSequence multiplies in, one per hash (they do not
    depend on the data)."""
    out, h = [], start
    for _ in range(n):
        h_used = h
        h = (h * mult) & _M32
        out.append((h_used, h))
    return out


# mix_entropy: 4 hashes of the entropy words, then 12 of the pool's words (pool size 4)
_MIX_CONSTS = _hash_consts(_INIT_A, _MULT_A, 16)
_STATE_CONSTS = _hash_consts(_INIT_B, _MULT_B, 8)


def _hashmix(v, consts):
    xor, mult = consts
    v = (v ^ np.uint32(xor)) * np.uint32(mult)
    return v ^ (v >> np.uint32(16))


def _mix(x, y):
    r = np.uint32(_MIX_L) * x - np.uint32(_MIX_R) * y
    return r ^ (r >> np.uint32(16))


def _pcg_block(base: int) -> list:
    """(state, inc) of PCG64(seed) for the seeds base .. base + 63 (all below 2**64)."""
    seeds = np.arange(base, base + _BLOCK, dtype=np.uint64)
    lo = (seeds & np.uint64(_M32)).astype(np.uint32)
    hi = (seeds >> np.uint64(32)).astype(np.uint32)
    zero = np.zeros(_BLOCK, dtype=np.uint32)
    # the entropy's words: one below 2**32, two above (a block never straddles 2**32)
    entropy = [lo, hi] if base >= 1 << 32 else [lo]
    consts = iter(_MIX_CONSTS)
    with np.errstate(over="ignore"):
        pool = [_hashmix(entropy[i] if i < len(entropy) else zero, next(consts)) for i in range(4)]
        for src in range(4):
            for dst in range(4):
                if src != dst:
                    pool[dst] = _mix(pool[dst], _hashmix(pool[src], next(consts)))
        words = [_hashmix(pool[i % 4], _STATE_CONSTS[i]) for i in range(8)]
    w = [word.astype(np.uint64).tolist() for word in words]
    out = []
    for k in range(_BLOCK):
        u0 = w[0][k] | (w[1][k] << 32)
        u1 = w[2][k] | (w[3][k] << 32)
        u2 = w[4][k] | (w[5][k] << 32)
        u3 = w[6][k] | (w[7][k] << 32)
        inc = ((((u2 << 64) | u3) << 1) | 1) & _M128
        state = ((inc + ((u0 << 64) | u1)) * _PCG_MULT + inc) & _M128
        out.append((state, inc))
    return out


_BITS = np.random.PCG64(0)
_GENERATOR = np.random.Generator(_BITS)
_STATE = {"bit_generator": "PCG64", "state": {"state": 0, "inc": 1},
          "has_uint32": 0, "uinteger": 0}


def _set_state_by_dict(state: int, inc: int, bits=_BITS) -> None:
    bits.state = {"bit_generator": "PCG64", "state": {"state": state, "inc": inc},
                  "has_uint32": 0, "uinteger": 0}


_M64 = (1 << 64) - 1
_ZEROS = bytes(8)


def _state_views(bits):
    """Memoryviews of the PCG64 state words and of its cached fields, or None.

    ``PCG64.state = {...}`` validates a dict on every call (about half of a
    reading's seeding).  numpy's bit generator exposes the address of its state
    (``ctypes.state_address``: a ``pcg64_state``, whose first member points at the
    generator's two 128-bit words, state then increment, least significant half
    first on this machine, and whose ``has_uint32``/``uinteger`` follow).
    """
    import ctypes as C
    import sys

    if sys.byteorder != "little":
        return None
    try:
        address = bits.ctypes.state_address
        words = (C.c_uint8 * 32).from_address(C.c_void_p.from_address(address).value)
        cached = (C.c_uint8 * 8).from_address(address + C.sizeof(C.c_void_p))
        return memoryview(words).cast("B"), memoryview(cached).cast("B")
    except (AttributeError, TypeError, ValueError):  # pragma: no cover - another numpy
        return None


def _direct_state_setter(bits=_BITS, generator=_GENERATOR):
    """A setter that writes the PCG64 state words of ``bits`` in place, or None.

    The setter writes the words (:func:`_state_views`), as 32 bytes into a
    memoryview of them (one copy), and clears the two cached fields.  That layout
    is numpy's, not a documented interface, so it is used only if it reproduces
    ``default_rng`` here for a few seeds, and the dict setter is kept otherwise.
    """
    views = _state_views(bits)
    if views is None:  # pragma: no cover - another numpy or machine
        return None
    words_view, cached_view = views

    def setter(state: int, inc: int) -> None:
        words_view[:] = _packed(state, inc)
        cached_view[:] = _ZEROS

    for seed in (0, 1, 63, 2**32 + 7, 2**63 + 5):
        base = seed - seed % _BLOCK
        setter(*_pcg_block(base)[seed - base])
        got = generator.standard_normal(4).tolist()
        if got != np.random.default_rng(seed).standard_normal(4).tolist():  # pragma: no cover
            return None
    setter(0, 1)   # the cached fields cleared
    return setter


def _packed(state: int, inc: int) -> bytes:
    """The 32 bytes of the PCG64 words (state, then increment; little-endian halves)."""
    return (state & _M64).to_bytes(8, "little") + (state >> 64).to_bytes(8, "little") \
        + (inc & _M64).to_bytes(8, "little") + (inc >> 64).to_bytes(8, "little")


#: whether the state words are written in place (the layout reproduces default_rng)
_DIRECT = _direct_state_setter() is not None
#: the blocks of :func:`_pcg_block` last used, by their first seed (at most 8 kept)
_BLOCKS: dict = {}
#: each thread's generator (:func:`_drawer`)
_LOCAL = threading.local()
_F64 = np.dtype(np.float64)


def _block(base: int) -> list:
    """:func:`_pcg_block` of ``base`` as (state, inc, packed words), kept."""
    block = _BLOCKS.get(base)
    if block is None:
        if len(_BLOCKS) >= 8:
            _BLOCKS.clear()
        block = _BLOCKS[base] = [(state, inc, _packed(state, inc))
                                 for state, inc in _pcg_block(base)]
    return block


def _drawer() -> tuple:
    """This thread's generator, made on its first reading: (the memoryview of its
    state words or None, its standard_normal, the array of the draws, that array's
    tolist, its bit generator).

    Each thread has its own (the reproduction's Dask workers read from several
    threads; numpy releases the GIL while it draws), so no lock is needed.  Its
    cached fields (``has_uint32``, ``uinteger``) are cleared once: only
    ``next_uint32`` sets them, and this generator draws standard normals only
    (``next_uint64`` and ``next_double``), so writing the state words is enough.
    """
    bits = np.random.PCG64(0)
    views = _state_views(bits) if _DIRECT else None
    if views is not None:
        views[1][:] = _ZEROS
    draws = np.empty(4)
    drawer = _LOCAL.drawer = (views and views[0], np.random.Generator(bits).standard_normal,
                              draws, draws.tolist, bits)
    return drawer


def seeded_normals(seed: int) -> list:
    """``numpy.random.default_rng(seed).standard_normal(4).tolist()``, for 0 <= seed < 2**64."""
    if seed >> 64:   # not 0 <= seed < 2**64 (a negative seed shifts to -1)
        return np.random.default_rng(seed).standard_normal(4).tolist()
    offset = seed & 63      # seed % _BLOCK
    base = seed - offset
    block = _BLOCKS.get(base) or _block(base)
    try:
        words, normal, draws, tolist, bits = _LOCAL.drawer
    except AttributeError:
        words, normal, draws, tolist, bits = _drawer()
    if words is not None:
        words[:] = block[offset][2]
    else:
        state, inc, _ = block[offset]
        _set_state_by_dict(state, inc, bits)
    normal(None, _F64, draws)   # the draws of standard_normal(4), into the array
    return tolist()
