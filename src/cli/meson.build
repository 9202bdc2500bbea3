tldropt_exe = executable('tldropt', 'main.c', dependencies : [app_dep], install : true)
