servodem_layer(io DEPS servodem_mesh servodem_core servodem_util)
