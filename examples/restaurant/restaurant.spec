# The restaurant of Raman, Xu and Kress-Gazit, "Avoiding Forgetfulness" (IROS 2012): Example 1,
# written as the paper's Listing 2 in the grammar with implicit memory.
# Compile with `mnemo compile restaurant.spec --explain` to see the memory propositions it creates.


======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
wear_tux, 1

CompileOptions:
parser: memory
use_region_bit_encoding: True
# The map's regions are the only places: the area between the loading dock and the entrance is a
# wall, not free space to cross (LTLMoP would otherwise decompose it into regions "others").
decompose: False

Customs: # List of custom propositions

RegionFile: # Relative path of region description file
restaurant.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
truck, 1
customer, 1
order, 1


======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts in entrance.

# Listing 2, one sentence a line as in the paper.
Go to check_in_desk.
After the first time you have sensed truck, go to loading_dock.
Only once you have visited loading_dock then do wear_tux from now on.
Group dining_rooms is room1, room2, room3
After you have sensed customer then visit all dining_rooms until you are sensing order.
After each time you have sensed order, go to kitchen.

# An assumption the paper's text implies: orders are made by the customers in the dining rooms and
# the robot "places the order with the chefs" in the kitchen (Example 1; Fig. 4(b)), so no order is
# sensed while the robot is in the kitchen. Without it the environment could freeze the robot there:
# the memory of an order is reset on arrival in the kitchen (type *4), so an order sensed in the
# kitchen sets nothing and its stay-there keeps the robot in place; alternating it with a customer's
# stay (type 4, whose memory the order resets) would hold the robot in the kitchen for ever.
If you were in kitchen then do not order.
