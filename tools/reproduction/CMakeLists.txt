# SPDX-License-Identifier: BSD-2-Clause
# The report's figures: avalanche_profiles prints the profiles of Fig. 8 through the model's C
# API (the FMU reports scalars only); the figN.py scripts and run.sh do the rest.
add_executable(avalanche_profiles avalanche_profiles.c)
target_link_libraries(avalanche_profiles PRIVATE drum_model)
