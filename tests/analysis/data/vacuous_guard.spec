# A task for mnemo check's vacuous-requirement (issue 19): the alarm is assumed never to sound, so
# the sentence about it never asks anything (its condition can never hold).

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
light, 1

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
Environment starts with not alarm.
Always not alarm.
If you are sensing alarm then do light.
Repeatedly visit lab.
Repeatedly visit lobby.
