# A misspelt key must be refused, not ignored.
name: bad
contact:
  mu_typo: 0.5
