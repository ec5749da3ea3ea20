servodem_layer(script DEPS servodem_util)
