
robot-7*
the red one