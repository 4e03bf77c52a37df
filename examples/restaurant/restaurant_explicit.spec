# The same restaurant task as restaurant.spec, written as the paper's Listing 3: LTLMoP's
# structured English with every memory proposition (memo_*) declared and updated by hand.
# The paper's line 10 says "If you are activating memo_dock then visit all dining_rooms"; memo_dock
# is evidently a misprint for memo_customer (defined on line 8 and otherwise unused), written so here.


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
wear_tux, 1

CompileOptions:
parser: structured
use_region_bit_encoding: True
# The map's regions are the only places: the area between the loading dock and the entrance is a
# wall, not free space to cross (LTLMoP would otherwise decompose it into regions "others").
decompose: False

Customs: # List of custom propositions
memo_check_in
memo_truck
memo_dock
memo_customer
memo_order

RegionFile: # Relative path of region description file
restaurant.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
truck, 1
customer, 1
order, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in entrance with false

Do memo_check_in if and only if you are in check_in_desk or you were activating memo_check_in
Repeatedly visit memo_check_in
Do memo_truck if and only if you are sensing truck or you were activating memo_truck
Do memo_dock if and only if you are in loading_dock or you were activating memo_dock
If you are activating memo_truck then visit memo_dock
If you are activating memo_dock then do wear_tux
If you are not activating memo_dock then do not wear_tux
Do memo_customer if and only if (you are sensing customer or you were activating memo_customer) and you are not sensing order
Group dining_rooms is room1, room2, room3
If you are activating memo_customer then visit all dining_rooms
Do memo_order if and only if (you are sensing order or you were activating memo_order) and you are not in kitchen
If you are activating memo_order then visit kitchen

# The same assumption as in restaurant.spec: no order is sensed in the kitchen.
If you were in kitchen then do not order
