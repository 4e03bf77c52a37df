# Issue #27, the shortest route: patrolling start and dock, two steps apart through the yard and
# three, but shorter, through b and c (detour.regions).

CompileOptions:
parser: memory
decompose: False

RegionFile:
detour.regions

Spec:
Robot starts in start.
Patrol start and dock.
