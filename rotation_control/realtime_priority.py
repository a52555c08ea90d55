# Copyright 2026 rotation_control developers
# SPDX-License-Identifier: BSD-3-Clause
"""SCHED_FIFO for the threads that keep time: the servo bus loop, and the emulated servos.

Not in the paper. A control loop on a shared computer keeps its deadlines only if other work
cannot preempt it; on Linux that is a real-time scheduling class (``SCHED_FIFO``), as ros2_control
runs its loop. The emulator's serving thread stands for the servos' own microcontrollers, which
no load on the host can slow: at ``SCHED_FIFO`` it answers within its processing time under a CPU
hog instead of whenever the scheduler lets it (``rotation-control bench bus_latency``).
"""
import os

ENV = 'ROTATION_CONTROL_REALTIME_PRIORITY'   # set by either launcher for a realtime process


def set_fifo(priority: int, thread: int = 0) -> str:
    """Run `thread` (a thread id; 0: the calling one) under SCHED_FIFO at `priority` (1..99).

    0 leaves it as it is. Returns '' on success (or for 0), else why it was refused (needs
    CAP_SYS_NICE or an rtprio limit); the caller logs that and runs on at normal priority.
    """
    if priority <= 0:
        return ''
    try:
        os.sched_setscheduler(thread, os.SCHED_FIFO, os.sched_param(int(priority)))
    except ProcessLookupError:   # a thread that ended meanwhile
        return ''
    except (AttributeError, PermissionError, OSError) as exc:
        return (f'cannot run at SCHED_FIFO priority {priority} ({exc}); deadlines may be missed '
                'under load (needs CAP_SYS_NICE or an rtprio limit)')
    return ''


def fifo_permitted(priority: int) -> bool:
    """Whether this process may run at SCHED_FIFO `priority`: tried on the calling thread, undone."""
    try:
        policy, param = os.sched_getscheduler(0), os.sched_getparam(0)
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(int(priority)))
    except (AttributeError, PermissionError, OSError):
        return False
    os.sched_setscheduler(0, policy, param)
    return True


def promote_threads(priority: int) -> str:
    """Every thread of this process to SCHED_FIFO `priority` (threads made later inherit it).

    Returns '' on success (or for 0), else why it was refused.
    """
    try:
        tids = [int(t) for t in os.listdir('/proc/self/task')]
    except OSError:
        tids = [0]
    for tid in tids:
        problem = set_fifo(priority, tid)
        if problem:
            return problem
    return ''


def promote_from_environment() -> tuple[int, str]:
    """Promote every thread to the priority in ``$ROTATION_CONTROL_REALTIME_PRIORITY``, if set.

    Called once a process has started (imports, models, nodes made): a start-up of several CPU
    seconds at SCHED_FIFO would hold a core that other threads of that priority, the bus loop's
    among them, cannot take back (FIFO does not share a priority's time). Returns (priority asked
    for, '' or why it was refused).
    """
    text = os.environ.get(ENV, '').strip()
    if not text:
        return 0, ''
    try:
        priority = int(text)
    except ValueError:
        return 0, f'{ENV}={text!r} is not an integer 1..99; running at normal priority'
    return priority, promote_threads(priority)
