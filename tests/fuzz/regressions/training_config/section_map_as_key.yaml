agent:
  {a: 1}: 2
