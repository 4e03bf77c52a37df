# bench/strategies.cpp: a mission-pattern task with an environment liveness (examples/missions' map).

Sensors:
call, 1

CompileOptions:
parser: memory
decompose: False

RegionFile:
../../examples/missions/wards.regions

Spec:
Robot starts in hall.
Infinitely often call.
Patrol lab and ward.
After each time you have sensed call, go to office eventually.
If you were in office then do not call.
