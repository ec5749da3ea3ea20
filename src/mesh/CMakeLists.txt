servodem_layer(mesh DEPS servodem_core Eigen3::Eigen assimp::assimp)
