# Install rules and CPack configuration live here (issue: packaging).
