# The task of docs/tutorial.md: a robot goes back and forth between the hall and the kitchen, and
# each time it hears the doorbell it goes to the office, however long ago the bell rang.
# Run: mnemo simulate house.spec --scenario bell.json --out out


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
light, 1

CompileOptions:
parser: memory
use_region_bit_encoding: True
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
house.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
bell, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in hall.

Repeatedly visit kitchen.
Repeatedly visit hall.
After each time you have sensed bell, go to office.
If you are in office then do light.

# An assumption: nobody rings while the robot is in the office. Without it the bell could ring on
# every step the robot leaves the office, and each ring makes the robot stay where it is.
If you were in office then do not bell.
