servodem_layer(io DEPS servodem_core servodem_mesh)
