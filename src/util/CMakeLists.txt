servodem_layer(util DEPS fmt::fmt)
