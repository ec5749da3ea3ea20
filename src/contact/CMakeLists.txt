servodem_layer(contact DEPS servodem_util)
