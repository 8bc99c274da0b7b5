std_msgs/Header header
Placard[] placards
