# Every test is a TAP program (tests/tap.h). Tests mirror the source folders.
test_inc = include_directories('.')
subdir('core')
subdir('model')
subdir('io')
subdir('ocp')
subdir('solver')
subdir('app')
subdir('cli')
