# The scenario script (a timed list of operator and world events) and its player: pure C++, read
# from a common::Config; processes/scenario turns the events into LCM messages.
stride_add_library(NAME scenario DEPS stride_common)
