# A normal law that dem::NormalLaws does not define must stop the plan.
name: bad
contact:
  normal_law: hookean
