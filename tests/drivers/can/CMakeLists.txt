# The CAN output on the host: its encoding against hand-computed bytes and against canmatrix
# reading config/handgrid.dbc, its transmit queue, and its schedule on an in-memory bus.
handgrid_add_test(handgrid_can_tests
  SOURCES can_frame_codec_test.cpp can_transmit_queue_test.cpp can_output_test.cpp
          can_dbc_peer_test.cpp
  LIBS handgrid_can)
