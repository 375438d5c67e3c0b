"""How long the suite waits for the endpoint: one table, per kind of wait, scaled by the profile.

Every wait of the suite for a message names its kind here instead of guessing a number at the call.
The seconds are those of the ``standard`` profile; ``quick`` halves them, ``thorough`` triples them
(``RunOptions.scaled``). A wait never outlasts its case's budget, and no case outlasts the run's bound.

| kind | s | what is awaited |
|---|---|---|
| reply | 5 | the reply to an instantaneous command, and the barrier after it |
| barrier | 5 | ``[2097][n]`` after ``SyncCmdQueue(n)`` (or the fallback barrier) |
| activation | 15 | ``[2000]``/``[2004]``: brakes and power stages of a real robot take seconds |
| motion | 30 | the end of a suite move (``[3030]`` checkpoint, EOB) at the suite's velocity |
| connect | 5 | a TCP connection |
| banner | 5 | the first message of a connection (``[3000]``) |
| first-message | 3 | anything at all from a new connection (connection rules) |
| event | 3 | a state or event message a command causes ([2050], [2051], [3013] …) |
| step | 10 | the messages of one safety-sequence step after its stimulus |
| fault | 5 | the messages of a fault raised on the stimulus port |
| liveness | 2 | any answer to the liveness probe (``GetStatusRobot``, or a new connection's banner) |
"""

from __future__ import annotations

import enum


class Wait(enum.StrEnum):
    REPLY = "reply"
    BARRIER = "barrier"
    ACTIVATION = "activation"
    MOTION = "motion"
    CONNECT = "connect"
    BANNER = "banner"
    FIRST_MESSAGE = "first-message"
    EVENT = "event"
    STEP = "step"
    FAULT = "fault"
    LIVENESS = "liveness"


#: Seconds under the ``standard`` profile (the table of the module docstring).
WAIT_SECONDS: dict[Wait, float] = {
    Wait.REPLY: 5.0,
    Wait.BARRIER: 5.0,
    Wait.ACTIVATION: 15.0,
    Wait.MOTION: 30.0,
    Wait.CONNECT: 5.0,
    Wait.BANNER: 5.0,
    Wait.FIRST_MESSAGE: 3.0,
    Wait.EVENT: 3.0,
    Wait.STEP: 10.0,
    Wait.FAULT: 5.0,
    Wait.LIVENESS: 2.0,
}

#: The bound of a whole run under the ``standard`` profile (scaled like the waits: quick 90 s,
#: thorough 540 s; ``--max-duration`` sets it). Whatever the endpoint does — silent, slow, wrong in
#: every reply, gone halfway — the run ends by then; cases not run by then are ``error`` with that reason.
RUN_BOUND_S = 180.0
