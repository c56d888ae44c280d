/**
 * Augmentations, all in jME coordinates of the scene's site frame: billboard captions
 * ({@link org.indoorar.scene.aug.CaptionControl}), the navigation arrow
 * ({@link org.indoorar.scene.aug.ArrowControl}), defect marks at picked points
 * ({@link org.indoorar.scene.aug.Marks}), thick path lines ({@link org.indoorar.scene.aug.Tubes}) and
 * the video background of AR mode ({@link org.indoorar.scene.aug.VideoBackgroundState}).
 */
package org.indoorar.scene.aug;
