hpomdp_add_test(closed_loop_test SOURCES closed_loop_test.cc LIBS hpomdp::diagrams)
hpomdp_add_test(experiment_test SOURCES experiment_test.cc LIBS hpomdp::diagrams)
