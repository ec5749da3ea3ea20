servodem_layer(mesh DEPS servodem_util Eigen3::Eigen assimp::assimp)
