% Tweety (Gelfond and Kahl, ch. 5): birds normally fly; penguins are strong
% exceptions (they do not fly); a bird that may be a penguin is a weak exception,
% so nothing is concluded about it.
%   sam is a bird known not to be a penguin: flies(sam).
%   tweety is a penguin: -flies(tweety).
%   pat is a bird of unknown kind: neither flies(pat) nor -flies(pat).

sorts
  animal.

objects
  tweety, sam, pat : animal.

statics
  bird(animal).
  penguin(animal).
  flies(animal).

laws
  bird(tweety).
  bird(sam).
  bird(pat).
  penguin(tweety).
  -penguin(sam).
  -flies(X) if penguin(X).                  % strong exception: refutes the conclusion

defaults
  birds_fly: flies(X) if bird(X) unless penguin(X).   % weak exception: X may be a penguin
