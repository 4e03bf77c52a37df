# Every sentence form of LTLMoP's structured English (docs/grammar.md).
# Run: mnemo compile structured.spec --explain


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
light, 1
beep, 1

CompileOptions:
parser: structured
use_region_bit_encoding: True
decompose: True

Customs: # List of custom propositions
busy

RegionFile: # Relative path of region description file
rooms.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
bell, 1
smoke, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Env starts with false
Robot starts in hall with false

Visit kitchen
Go to office
Infinitely often not smoke
Repeatedly visit garden
Always not between kitchen and office
Never within 20 of garden and smoke
Do not beep

If you are sensing bell then do light
If you were in kitchen then do not light
If you activated beep then do beep
If you did not sense bell then visit hall
If you are sensing smoke then stay there
Do beep if and only if you are sensing smoke
Do not light unless you are in office

Group rooms is hall, kitchen, office
Visit all rooms
If you are in any rooms then do not beep
Group spots is garden, between kitchen and office
If you are in any spots then do beep

busy is set on you are sensing bell and reset on you are in office
light is toggled on you are sensing smoke and you are in near garden
