start: [10, 10, 5]
goal: [50, 50, 10]
layout:
  static:
    ? [sphere]
    : {count: 1, radius: 1}
