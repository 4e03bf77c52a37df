# bench/strategies.cpp: a mission-pattern task with an environment liveness (examples/missions' map).

Sensors:
go, 1

CompileOptions:
parser: memory
decompose: False

RegionFile:
../../examples/missions/wards.regions

Spec:
Robot starts in hall.
Stay in hall until you have sensed go.
Infinitely often go.
Patrol lab and ward.
