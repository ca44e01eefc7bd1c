# tests of the pipeline module (suite 'pipeline', issue 16)
test('pipeline', executable('test_pipeline', 'test_pipeline.c',
  include_directories : test_inc, dependencies : [lw_pipeline_dep]), suite : 'pipeline',
  timeout : 120)
