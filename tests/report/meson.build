# tests for src/report and src/schedule (writers on task objects, without a solve)
test('schedule_csv', executable('test_schedule_csv', 'test_schedule_csv.c', include_directories : test_inc,
  dependencies : [report_dep]), protocol : 'tap', suite : 'report')
