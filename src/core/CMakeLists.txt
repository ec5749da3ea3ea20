servodem_layer(core DEPS servodem_script)
