# One static library per layer; order follows the dependency direction.
subdir('core')
subdir('model')
subdir('plot')
subdir('sim')
subdir('io')
subdir('ocp')
subdir('solver')
subdir('app')
