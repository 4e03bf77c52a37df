# Issue #27, the first task: a patrol that nothing ties to the call the environment promises.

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
Patrol lab and ward1.
