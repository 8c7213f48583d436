# SPDX-License-Identifier: BSD-2-Clause
# Examples built with the product: the companion FMUs of the coupled drum.
add_subdirectory(DCMotorPI)
add_subdirectory(DrumMotor)
