servodem_layer(core DEPS servodem_script servodem_util)
