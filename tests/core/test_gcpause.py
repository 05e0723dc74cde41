"""The collector pause restores whatever state it found."""

from __future__ import annotations

import gc

from plateflow.gcpause import gc_paused


def test_pause_restores_the_collector_even_after_an_error():
    assert gc.isenabled()
    try:
        with gc_paused():
            assert not gc.isenabled()
            raise RuntimeError("boom")
    except RuntimeError:
        pass
    assert gc.isenabled()


def test_pause_leaves_a_disabled_collector_disabled():
    gc.disable()
    try:
        with gc_paused():
            assert not gc.isenabled()
        assert not gc.isenabled()
    finally:
        gc.enable()


def test_freeze_moves_what_the_block_made_out_of_the_collectors_reach():
    gc.unfreeze()
    try:
        with gc_paused():
            kept = [[] for _ in range(1000)]
        assert gc.get_freeze_count() == 0  # a plain pause freezes nothing
        with gc_paused(freeze=True):
            kept += [[] for _ in range(1000)]
            assert not gc.isenabled()
        assert gc.isenabled()
        assert gc.get_freeze_count() >= 2000  # the block's lists among them
        gc.disable()
        with gc_paused(freeze=True):  # a collector it did not turn off: nothing to do
            pass
        assert not gc.isenabled()
    finally:
        gc.enable()
        gc.unfreeze()
