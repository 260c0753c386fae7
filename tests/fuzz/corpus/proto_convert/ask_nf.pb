
the unicorn