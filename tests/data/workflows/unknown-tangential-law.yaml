# A tangential law that dem::TangentialLaws does not define must stop the plan.
name: bad
contact:
  tangential_law: hookean
