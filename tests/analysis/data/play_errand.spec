# A task for the tests of `mnemo play` (realizable): the user plays the environment. The robot
# shuttles between the lab and the lobby, beeps while the alarm is on, and goes to the hall after
# each visitor; the environment promises that a visitor is sensed for one step at a time.

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
beep, 1

CompileOptions:
parser: memory
use_region_bit_encoding: True
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
wing.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
alarm, 1
visitor, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in lobby.
Always not pharmacy.
If you were sensing visitor then do not visitor.
Do beep if and only if you are sensing alarm.
Visit lab.
Visit lobby.
After each time you have sensed visitor, go to hall.
