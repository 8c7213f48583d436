# acc_run: drum_bench's loop with an input switch and theta(t) series (sweep.py).
add_executable(acc_run acc_run.c)
target_link_libraries(acc_run PRIVATE drum_study)
