# Issue #27, the second task: wait in the lobby for a call (one is enough), then visit ward2 again
# and again.

Sensors:
call, 1

CompileOptions:
parser: memory
decompose: False

RegionFile:
six_rooms.regions

Spec:
Robot starts in lobby.
Infinitely often call.
Stay in lobby until you have sensed call.
Repeatedly visit ward2.
