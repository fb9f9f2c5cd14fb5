model:
  field_grid: 201.0
