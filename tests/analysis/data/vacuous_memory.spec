# A task for mnemo check's vacuous-requirement (issue 19): the alarm is assumed never to sound, so
# the memory the third sentence makes is never set, and the sentence never asks the robot anything.
# One cause, one finding: memory-never-set tells it, and vacuous-requirement stays silent.

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)

CompileOptions:
parser: memory
use_region_bit_encoding: True
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
wing.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
alarm, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in lobby.
Always not alarm.
After each time you have sensed alarm, go to lab.
Repeatedly visit hall.
